<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_113" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-7503.315,6394.202 -7497.372,6390.074 -7499.653,6386.789 -7505.597,6390.917 -7503.315,6394.202"/>
    <poly id="crosswalk_114" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-7485.312,6406.599 -7491.045,6411.014 -7488.605,6414.183 -7482.871,6409.768 -7485.312,6406.599"/>
</additional>
