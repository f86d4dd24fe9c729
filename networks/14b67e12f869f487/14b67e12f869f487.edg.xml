<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="212" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8565.213,2056.798 8628.743,2079.624">
        <param key="womd_lane_id" value="212"/>
    </edge>
    <edge id="213" from="n1" to="J0" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8566.349,2053.637 8629.879,2076.463">
        <param key="womd_lane_id" value="213"/>
    </edge>
    <edge id="214" from="J0" to="n2" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8627.607,2082.785 8564.077,2059.96">
        <param key="womd_lane_id" value="214"/>
    </edge>
    <edge id="215" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8626.471,2085.947 8562.942,2063.121">
        <param key="womd_lane_id" value="215"/>
    </edge>
    <edge id="216" from="n4" to="J0" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8653.761,2007.545 8647.058,2069.332">
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="217" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8643.718,2068.97 8650.422,2007.183">
        <param key="womd_lane_id" value="217"/>
    </edge>
    <edge id="218" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8724.283,2109.772 8655.441,2091.598">
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="219" from="n7" to="J0" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8723.426,2113.02 8654.583,2094.846">
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="220" from="J0" to="n8" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8656.298,2088.35 8725.141,2106.524">
        <param key="womd_lane_id" value="220"/>
    </edge>
    <edge id="221" from="J0" to="n9" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8657.156,2085.102 8725.998,2103.276">
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="222" from="n10" to="J0" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8628.402,2159.355 8639.686,2098.053">
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="223" from="J0" to="n11" priority="2" numLanes="1" speed="11.176" width="3.359" spreadType="center" disallow="pedestrian" shape="8642.99,2098.661 8631.705,2159.963">
        <param key="womd_lane_id" value="223"/>
    </edge>
</edges>
