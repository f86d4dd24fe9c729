<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_317" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-8741.813,-5216.835 -8748.86,-5215.417 -8748.071,-5211.496 -8741.024,-5212.913 -8741.813,-5216.835"/>
</additional>
