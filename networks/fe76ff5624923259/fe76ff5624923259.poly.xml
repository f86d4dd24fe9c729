<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_276" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5093.478,-2400.295 -5091.071,-2406.813 -5094.824,-2408.199 -5097.23,-2401.68 -5093.478,-2400.295"/>
    <poly id="crosswalk_277" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5075.052,-2401.442 -5077.116,-2394.807 -5073.297,-2393.619 -5071.233,-2400.254 -5075.052,-2401.442"/>
    <poly id="crosswalk_278" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5083.49,-2390.814 -5090.366,-2391.813 -5090.941,-2387.855 -5084.065,-2386.855 -5083.49,-2390.814"/>
</additional>
