<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="218" from="n0" to="J0" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7677.342,7659.544 -7601.683,7680.746">
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="219" from="n1" to="J0" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7676.437,7656.315 -7600.778,7677.517">
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="220" from="n2" to="J0" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7675.532,7653.086 -7599.873,7674.288">
        <param key="womd_lane_id" value="220"/>
    </edge>
    <edge id="221" from="J0" to="n3" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7602.588,7683.976 -7678.247,7662.773">
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="222" from="J0" to="n4" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7603.493,7687.205 -7679.152,7666.002">
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="223" from="n5" to="J0" priority="2" numLanes="1" speed="13.411" width="3.354" spreadType="center" disallow="pedestrian" shape="-7556.437,7605.925 -7579.462,7668.433">
        <param key="womd_lane_id" value="223"/>
    </edge>
    <edge id="224" from="J0" to="n6" priority="2" numLanes="1" speed="13.411" width="3.354" spreadType="center" disallow="pedestrian" shape="-7582.609,7667.274 -7559.584,7604.765">
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="225" from="n7" to="J0" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7519.913,7707.574 -7575.365,7691.686">
        <param key="womd_lane_id" value="225"/>
    </edge>
    <edge id="226" from="n8" to="J0" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7520.836,7710.798 -7576.289,7694.91">
        <param key="womd_lane_id" value="226"/>
    </edge>
    <edge id="227" from="n9" to="J0" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7521.76,7714.022 -7577.213,7698.133">
        <param key="womd_lane_id" value="227"/>
    </edge>
    <edge id="228" from="J0" to="n10" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7574.442,7688.462 -7518.989,7704.351">
        <param key="womd_lane_id" value="228"/>
    </edge>
    <edge id="229" from="J0" to="n11" priority="2" numLanes="1" speed="17.882" width="3.354" spreadType="center" disallow="pedestrian" shape="-7573.518,7685.238 -7518.065,7701.127">
        <param key="womd_lane_id" value="229"/>
    </edge>
    <edge id="230" from="n12" to="J0" priority="2" numLanes="1" speed="13.411" width="3.354" spreadType="center" disallow="pedestrian" shape="-7617.436,7780.212 -7594.841,7704.027">
        <param key="womd_lane_id" value="230"/>
    </edge>
    <edge id="231" from="J0" to="n13" priority="2" numLanes="1" speed="13.411" width="3.354" spreadType="center" disallow="pedestrian" shape="-7591.626,7704.98 -7614.221,7781.166">
        <param key="womd_lane_id" value="231"/>
    </edge>
</edges>
