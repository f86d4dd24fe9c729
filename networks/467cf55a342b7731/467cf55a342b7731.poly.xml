<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_198" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-6257.753,-5742.738 -6250.859,-5740.584 -6249.665,-5744.402 -6256.559,-5746.556 -6257.753,-5742.738"/>
</additional>
