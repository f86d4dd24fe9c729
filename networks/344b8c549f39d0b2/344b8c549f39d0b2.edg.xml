<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="68" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7896.545,-4616.865 7953.829,-4587.881">
        <param key="womd_lane_id" value="68"/>
    </edge>
    <edge id="69" from="n1" to="J0" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7898.11,-4619.959 7955.394,-4590.975">
        <param key="womd_lane_id" value="69"/>
    </edge>
    <edge id="70" from="J0" to="n2" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7952.263,-4584.786 7894.979,-4613.77">
        <param key="womd_lane_id" value="70"/>
    </edge>
    <edge id="71" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7950.697,-4581.692 7893.413,-4610.676">
        <param key="womd_lane_id" value="71"/>
    </edge>
    <edge id="72" from="n4" to="J0" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="8005.253,-4653.728 7975.741,-4592.811">
        <param key="womd_lane_id" value="72"/>
    </edge>
    <edge id="73" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7972.62,-4594.323 8002.132,-4655.24">
        <param key="womd_lane_id" value="73"/>
    </edge>
    <edge id="74" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="8031.581,-4547.529 7978.374,-4572.101">
        <param key="womd_lane_id" value="74"/>
    </edge>
    <edge id="75" from="n7" to="J0" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="8030.127,-4544.381 7976.92,-4568.953">
        <param key="womd_lane_id" value="75"/>
    </edge>
    <edge id="76" from="J0" to="n8" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7979.828,-4575.249 8033.035,-4550.677">
        <param key="womd_lane_id" value="76"/>
    </edge>
    <edge id="77" from="J0" to="n9" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7981.282,-4578.398 8034.489,-4553.826">
        <param key="womd_lane_id" value="77"/>
    </edge>
    <edge id="78" from="n10" to="J0" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7915.18,-4518.011 7954.647,-4566.49">
        <param key="womd_lane_id" value="78"/>
    </edge>
    <edge id="79" from="J0" to="n11" priority="2" numLanes="1" speed="11.176" width="3.468" spreadType="center" disallow="pedestrian" shape="7957.336,-4564.301 7917.869,-4515.822">
        <param key="womd_lane_id" value="79"/>
    </edge>
</edges>
