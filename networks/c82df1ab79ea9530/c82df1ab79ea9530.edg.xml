<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="296" from="n0" to="J0" priority="1" numLanes="1" speed="13.411" width="3.489" spreadType="center" disallow="pedestrian" shape="-5262.61,7008.127 -5204.472,7052.545">
        <param key="womd_lane_id" value="296"/>
    </edge>
    <edge id="297" from="J0" to="n1" priority="2" numLanes="1" speed="13.411" width="3.489" spreadType="center" disallow="pedestrian" shape="-5206.591,7055.318 -5264.729,7010.899">
        <param key="womd_lane_id" value="297"/>
    </edge>
    <edge id="298" from="n2" to="J0" priority="2" numLanes="1" speed="11.176" width="3.489" spreadType="center" disallow="pedestrian" shape="-5116.255,7019.385 -5178.825,7056.861">
        <param key="womd_lane_id" value="298"/>
    </edge>
    <edge id="299" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.489" spreadType="center" disallow="pedestrian" shape="-5180.618,7053.868 -5118.048,7016.392">
        <param key="womd_lane_id" value="299"/>
    </edge>
    <edge id="300" from="n4" to="J0" priority="1" numLanes="1" speed="13.411" width="3.489" spreadType="center" disallow="pedestrian" shape="-5122.017,7122.457 -5181.993,7074.538">
        <param key="womd_lane_id" value="300"/>
    </edge>
    <edge id="301" from="J0" to="n5" priority="2" numLanes="1" speed="13.411" width="3.489" spreadType="center" disallow="pedestrian" shape="-5179.815,7071.812 -5119.839,7119.731">
        <param key="womd_lane_id" value="301"/>
    </edge>
    <edge id="302" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.489" spreadType="center" disallow="pedestrian" shape="-5262.454,7109.558 -5206.256,7070.412">
        <param key="womd_lane_id" value="302"/>
    </edge>
    <edge id="303" from="J0" to="n7" priority="2" numLanes="1" speed="11.176" width="3.489" spreadType="center" disallow="pedestrian" shape="-5204.262,7073.275 -5260.46,7112.421">
        <param key="womd_lane_id" value="303"/>
    </edge>
</edges>
