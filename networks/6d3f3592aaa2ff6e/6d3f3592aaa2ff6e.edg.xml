<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="78" from="n0" to="J0" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8635.96,3223.232 8679.81,3275.191">
        <param key="womd_lane_id" value="78"/>
    </edge>
    <edge id="79" from="n1" to="J0" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8638.595,3221.008 8682.445,3272.966">
        <param key="womd_lane_id" value="79"/>
    </edge>
    <edge id="80" from="J0" to="n2" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8677.174,3277.415 8633.325,3225.456">
        <param key="womd_lane_id" value="80"/>
    </edge>
    <edge id="81" from="J1" to="n3" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8674.539,3279.639 8630.689,3227.68">
        <param key="womd_lane_id" value="81"/>
    </edge>
    <edge id="82" from="n4" to="J0" priority="1" numLanes="1" speed="11.176" width="3.448" spreadType="center" disallow="pedestrian" shape="8766.166,3240.792 8698.139,3274.801">
        <param key="womd_lane_id" value="82"/>
    </edge>
    <edge id="83" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.448" spreadType="center" disallow="pedestrian" shape="8696.597,3271.717 8764.624,3237.707">
        <param key="womd_lane_id" value="83"/>
    </edge>
    <edge id="84" from="n6" to="J0" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8732.481,3339.722 8688.574,3290.447">
        <param key="womd_lane_id" value="84"/>
    </edge>
    <edge id="85" from="n7" to="J1" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8729.906,3342.016 8685.999,3292.741">
        <param key="womd_lane_id" value="85"/>
    </edge>
    <edge id="86" from="J0" to="n8" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8691.149,3288.153 8735.056,3337.428">
        <param key="womd_lane_id" value="86"/>
    </edge>
    <edge id="87" from="J0" to="n9" priority="2" numLanes="1" speed="13.411" width="3.448" spreadType="center" disallow="pedestrian" shape="8693.723,3285.859 8737.63,3335.133">
        <param key="womd_lane_id" value="87"/>
    </edge>
</edges>
