<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="38" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4616.364,-7348.459 -4560.238,-7330.78">
        <param key="womd_lane_id" value="38"/>
    </edge>
    <edge id="39" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4561.362,-7327.212 -4617.487,-7344.891">
        <param key="womd_lane_id" value="39"/>
    </edge>
    <edge id="40" from="n2" to="J0" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4523.148,-7396 -4541.968,-7338.653">
        <param key="womd_lane_id" value="40"/>
    </edge>
    <edge id="41" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4545.522,-7339.819 -4526.701,-7397.166">
        <param key="womd_lane_id" value="41"/>
    </edge>
    <edge id="42" from="n4" to="J0" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4469.3,-7313.811 -4533.675,-7321.456">
        <param key="womd_lane_id" value="42"/>
    </edge>
    <edge id="43" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4533.233,-7325.17 -4468.859,-7317.525">
        <param key="womd_lane_id" value="43"/>
    </edge>
    <edge id="44" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4573.399,-7254.488 -4554.358,-7312.824">
        <param key="womd_lane_id" value="44"/>
    </edge>
    <edge id="45" from="J0" to="n7" priority="2" numLanes="1" speed="11.176" width="3.74" spreadType="center" disallow="pedestrian" shape="-4550.803,-7311.663 -4569.843,-7253.328">
        <param key="womd_lane_id" value="45"/>
    </edge>
</edges>
