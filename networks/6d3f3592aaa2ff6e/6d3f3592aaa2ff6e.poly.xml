<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_107" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="8691.353,3272.41 8694.438,3278.579 8698.015,3276.791 8694.931,3270.622 8691.353,3272.41"/>
</additional>
