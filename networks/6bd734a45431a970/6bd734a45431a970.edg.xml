<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="167" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2996.126,-6952.166 -2924.602,-6929.819">
        <param key="womd_lane_id" value="167"/>
    </edge>
    <edge id="168" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2925.734,-6926.197 -2997.258,-6948.543">
        <param key="womd_lane_id" value="168"/>
    </edge>
    <edge id="169" from="n2" to="J0" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2871.193,-6990.956 -2905.22,-6931.836">
        <param key="womd_lane_id" value="169"/>
    </edge>
    <edge id="170" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2908.51,-6933.729 -2874.483,-6992.849">
        <param key="womd_lane_id" value="170"/>
    </edge>
    <edge id="171" from="n4" to="J0" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2843.411,-6881.52 -2903.893,-6916.95">
        <param key="womd_lane_id" value="171"/>
    </edge>
    <edge id="172" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2901.974,-6920.225 -2841.492,-6884.794">
        <param key="womd_lane_id" value="172"/>
    </edge>
    <edge id="173" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2954.622,-6847.196 -2920.988,-6910.899">
        <param key="womd_lane_id" value="173"/>
    </edge>
    <edge id="174" from="J0" to="n7" priority="2" numLanes="1" speed="11.176" width="3.795" spreadType="center" disallow="pedestrian" shape="-2917.632,-6909.127 -2951.266,-6845.424">
        <param key="womd_lane_id" value="174"/>
    </edge>
</edges>
