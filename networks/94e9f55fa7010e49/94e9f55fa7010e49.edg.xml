<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="59" from="n0" to="J0" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1666.195,-9011.014 1705.753,-8966.471">
        <param key="womd_lane_id" value="59"/>
    </edge>
    <edge id="60" from="n1" to="J0" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1668.838,-9013.361 1708.396,-8968.817">
        <param key="womd_lane_id" value="60"/>
    </edge>
    <edge id="61" from="J0" to="n2" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1703.111,-8964.124 1663.553,-9008.668">
        <param key="womd_lane_id" value="61"/>
    </edge>
    <edge id="62" from="J0" to="n3" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1700.468,-8961.777 1660.911,-9006.321">
        <param key="womd_lane_id" value="62"/>
    </edge>
    <edge id="63" from="n4" to="J0" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1787.99,-8999.953 1731.2,-8961.397">
        <param key="womd_lane_id" value="63"/>
    </edge>
    <edge id="64" from="n5" to="J0" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1789.975,-8997.029 1733.185,-8958.473">
        <param key="womd_lane_id" value="64"/>
    </edge>
    <edge id="65" from="J0" to="n6" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1729.215,-8964.321 1786.005,-9002.877">
        <param key="womd_lane_id" value="65"/>
    </edge>
    <edge id="66" from="J0" to="n7" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1727.229,-8967.245 1784.02,-9005.801">
        <param key="womd_lane_id" value="66"/>
    </edge>
    <edge id="67" from="n8" to="J0" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1769.401,-8896.726 1727.735,-8938.174">
        <param key="womd_lane_id" value="67"/>
    </edge>
    <edge id="68" from="n9" to="J0" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1766.908,-8894.22 1725.243,-8935.668">
        <param key="womd_lane_id" value="68"/>
    </edge>
    <edge id="69" from="J0" to="n10" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1730.228,-8940.679 1771.893,-8899.231">
        <param key="womd_lane_id" value="69"/>
    </edge>
    <edge id="70" from="J0" to="n11" priority="2" numLanes="1" speed="15.646" width="3.534" spreadType="center" disallow="pedestrian" shape="1732.72,-8943.185 1774.386,-8901.737">
        <param key="womd_lane_id" value="70"/>
    </edge>
    <edge id="71" from="n12" to="J0" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1646.54,-8897.425 1700.234,-8942.396">
        <param key="womd_lane_id" value="71"/>
    </edge>
    <edge id="72" from="n13" to="J0" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1644.271,-8900.134 1697.965,-8945.106">
        <param key="womd_lane_id" value="72"/>
    </edge>
    <edge id="73" from="J0" to="n14" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1702.503,-8939.687 1648.809,-8894.716">
        <param key="womd_lane_id" value="73"/>
    </edge>
    <edge id="74" from="J0" to="n15" priority="2" numLanes="1" speed="13.411" width="3.534" spreadType="center" disallow="pedestrian" shape="1704.772,-8936.978 1651.078,-8892.006">
        <param key="womd_lane_id" value="74"/>
    </edge>
</edges>
