<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_295" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-8360.622,8227.632 -8356.815,8221.462 -8360.219,8219.361 -8364.027,8225.532 -8360.622,8227.632"/>
    <poly id="crosswalk_296" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-8349.75,8220.18 -8343.801,8224.324 -8341.515,8221.042 -8347.464,8216.898 -8349.75,8220.18"/>
    <poly id="crosswalk_297" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-8341.782,8232.096 -8346.296,8237.77 -8343.165,8240.26 -8338.652,8234.586 -8341.782,8232.096"/>
    <poly id="crosswalk_298" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-8352.625,8237.212 -8358.644,8233.169 -8360.874,8236.49 -8354.855,8240.532 -8352.625,8237.212"/>
</additional>
