<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="267" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.625" spreadType="center" disallow="pedestrian" shape="-8421.844,8183.466 -8362.022,8220.379">
        <param key="womd_lane_id" value="267"/>
    </edge>
    <edge id="268" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.625" spreadType="center" disallow="pedestrian" shape="-8363.926,8223.464 -8423.748,8186.551">
        <param key="womd_lane_id" value="268"/>
    </edge>
    <edge id="269" from="n2" to="J0" priority="2" numLanes="1" speed="13.411" width="3.625" spreadType="center" disallow="pedestrian" shape="-8302.13,8161.34 -8342.43,8219.186">
        <param key="womd_lane_id" value="269"/>
    </edge>
    <edge id="270" from="J0" to="n3" priority="2" numLanes="1" speed="13.411" width="3.625" spreadType="center" disallow="pedestrian" shape="-8345.405,8217.113 -8305.104,8159.268">
        <param key="womd_lane_id" value="270"/>
    </edge>
    <edge id="271" from="n4" to="J0" priority="2" numLanes="1" speed="11.176" width="3.625" spreadType="center" disallow="pedestrian" shape="-8292.351,8278.361 -8341.254,8239.464">
        <param key="womd_lane_id" value="271"/>
    </edge>
    <edge id="272" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.625" spreadType="center" disallow="pedestrian" shape="-8338.997,8236.627 -8290.094,8275.524">
        <param key="womd_lane_id" value="272"/>
    </edge>
    <edge id="273" from="n6" to="J0" priority="2" numLanes="1" speed="13.411" width="3.625" spreadType="center" disallow="pedestrian" shape="-8392.366,8286.635 -8359.927,8238.331">
        <param key="womd_lane_id" value="273"/>
    </edge>
    <edge id="274" from="J0" to="n7" priority="2" numLanes="1" speed="13.411" width="3.625" spreadType="center" disallow="pedestrian" shape="-8356.917,8240.352 -8389.356,8288.656">
        <param key="womd_lane_id" value="274"/>
    </edge>
</edges>
