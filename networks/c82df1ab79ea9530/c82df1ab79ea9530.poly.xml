<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_304" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-1664.772,5466.386 -1659.571,5454.117 -1663.253,5452.556 -1668.455,5464.825 -1664.772,5466.386"/>
    <poly id="crosswalk_305" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-1655.384,5450.214 -1648.841,5448.954 -1649.597,5445.026 -1656.14,5446.286 -1655.384,5450.214"/>
    <poly id="crosswalk_306" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-1642.428,5481.473 -1648.96,5482.791 -1648.168,5486.712 -1641.637,5485.393 -1642.428,5481.473"/>
</additional>
