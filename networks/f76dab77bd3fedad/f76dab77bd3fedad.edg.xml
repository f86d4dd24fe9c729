<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="276" from="n0" to="J0" priority="2" numLanes="1" speed="17.882" width="3.774" spreadType="center" disallow="pedestrian" shape="-6967.907,-7622.854 -6902.832,-7617.64">
        <param key="womd_lane_id" value="276"/>
    </edge>
    <edge id="277" from="n1" to="J0" priority="2" numLanes="1" speed="17.882" width="3.774" spreadType="center" disallow="pedestrian" shape="-6967.606,-7626.616 -6902.531,-7621.402">
        <param key="womd_lane_id" value="277"/>
    </edge>
    <edge id="278" from="n2" to="J0" priority="2" numLanes="1" speed="17.882" width="3.774" spreadType="center" disallow="pedestrian" shape="-6967.304,-7630.377 -6902.229,-7625.164">
        <param key="womd_lane_id" value="278"/>
    </edge>
    <edge id="279" from="J0" to="n3" priority="2" numLanes="1" speed="17.882" width="3.774" spreadType="center" disallow="pedestrian" shape="-6903.133,-7613.878 -6968.208,-7619.092">
        <param key="womd_lane_id" value="279"/>
    </edge>
    <edge id="280" from="J0" to="n4" priority="2" numLanes="1" speed="17.882" width="3.774" spreadType="center" disallow="pedestrian" shape="-6903.435,-7610.116 -6968.51,-7615.33">
        <param key="womd_lane_id" value="280"/>
    </edge>
    <edge id="281" from="n5" to="J0" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6878.598,-7700.302 -6883.166,-7634.268">
        <param key="womd_lane_id" value="281"/>
    </edge>
    <edge id="282" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6874.833,-7700.041 -6879.401,-7634.007">
        <param key="womd_lane_id" value="282"/>
    </edge>
    <edge id="283" from="J0" to="n7" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6886.931,-7634.528 -6882.363,-7700.562">
        <param key="womd_lane_id" value="283"/>
    </edge>
    <edge id="284" from="J0" to="n8" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6890.695,-7634.788 -6886.128,-7700.823">
        <param key="womd_lane_id" value="284"/>
    </edge>
    <edge id="285" from="n9" to="J0" priority="2" numLanes="1" speed="20.117" width="3.774" spreadType="center" disallow="pedestrian" shape="-6791.6,-7612.252 -6867.449,-7612.487">
        <param key="womd_lane_id" value="285"/>
    </edge>
    <edge id="286" from="n10" to="J0" priority="2" numLanes="1" speed="20.117" width="3.774" spreadType="center" disallow="pedestrian" shape="-6791.612,-7608.479 -6867.46,-7608.713">
        <param key="womd_lane_id" value="286"/>
    </edge>
    <edge id="287" from="n11" to="J0" priority="2" numLanes="1" speed="20.117" width="3.774" spreadType="center" disallow="pedestrian" shape="-6791.624,-7604.705 -6867.472,-7604.939">
        <param key="womd_lane_id" value="287"/>
    </edge>
    <edge id="288" from="J0" to="n12" priority="2" numLanes="1" speed="20.117" width="3.774" spreadType="center" disallow="pedestrian" shape="-6867.437,-7616.261 -6791.588,-7616.026">
        <param key="womd_lane_id" value="288"/>
    </edge>
    <edge id="289" from="J0" to="n13" priority="2" numLanes="1" speed="20.117" width="3.774" spreadType="center" disallow="pedestrian" shape="-6867.425,-7620.035 -6791.577,-7619.8">
        <param key="womd_lane_id" value="289"/>
    </edge>
    <edge id="290" from="n14" to="J0" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6898.016,-7527.556 -6890.526,-7594.721">
        <param key="womd_lane_id" value="290"/>
    </edge>
    <edge id="291" from="n15" to="J0" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6901.767,-7527.975 -6894.277,-7595.139">
        <param key="womd_lane_id" value="291"/>
    </edge>
    <edge id="292" from="J0" to="n16" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6886.776,-7594.303 -6894.266,-7527.138">
        <param key="womd_lane_id" value="292"/>
    </edge>
    <edge id="293" from="J0" to="n17" priority="2" numLanes="1" speed="11.176" width="3.774" spreadType="center" disallow="pedestrian" shape="-6883.025,-7593.885 -6890.515,-7526.72">
        <param key="womd_lane_id" value="293"/>
    </edge>
</edges>
