<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="257" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.474" spreadType="center" disallow="pedestrian" shape="-5164.216,-2431.966 -5096.364,-2406.915">
        <param key="womd_lane_id" value="257"/>
    </edge>
    <edge id="258" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.474" spreadType="center" disallow="pedestrian" shape="-5097.567,-2403.656 -5165.419,-2428.707">
        <param key="womd_lane_id" value="258"/>
    </edge>
    <edge id="259" from="n2" to="J0" priority="2" numLanes="1" speed="11.176" width="3.474" spreadType="center" disallow="pedestrian" shape="-5008.419,-2375.256 -5071.826,-2394.981">
        <param key="womd_lane_id" value="259"/>
    </edge>
    <edge id="260" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.474" spreadType="center" disallow="pedestrian" shape="-5070.794,-2398.298 -5007.387,-2378.573">
        <param key="womd_lane_id" value="260"/>
    </edge>
    <edge id="261" from="n4" to="J0" priority="1" numLanes="1" speed="13.411" width="3.474" spreadType="center" disallow="pedestrian" shape="-5100.365,-2310.946 -5089.366,-2386.615">
        <param key="womd_lane_id" value="261"/>
    </edge>
    <edge id="262" from="J0" to="n5" priority="2" numLanes="1" speed="13.411" width="3.474" spreadType="center" disallow="pedestrian" shape="-5085.928,-2386.116 -5096.927,-2310.446">
        <param key="womd_lane_id" value="262"/>
    </edge>
</edges>
