<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="260" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.398" spreadType="center" disallow="pedestrian" shape="-4052.011,8028.197 -3988.395,8075.903">
        <param key="womd_lane_id" value="260"/>
    </edge>
    <edge id="261" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.398" spreadType="center" disallow="pedestrian" shape="-3990.434,8078.622 -4054.05,8030.916">
        <param key="womd_lane_id" value="261"/>
    </edge>
    <edge id="262" from="n2" to="J0" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3923.556,8033.628 -3961.565,8081.279">
        <param key="womd_lane_id" value="262"/>
    </edge>
    <edge id="263" from="n3" to="J0" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3920.899,8035.747 -3958.908,8083.398">
        <param key="womd_lane_id" value="263"/>
    </edge>
    <edge id="264" from="n4" to="J0" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3918.243,8037.866 -3956.251,8085.517">
        <param key="womd_lane_id" value="264"/>
    </edge>
    <edge id="265" from="n5" to="J0" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3915.586,8039.985 -3953.595,8087.636">
        <param key="womd_lane_id" value="265"/>
    </edge>
    <edge id="266" from="J0" to="n6" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3964.222,8079.159 -3926.213,8031.509">
        <param key="womd_lane_id" value="266"/>
    </edge>
    <edge id="267" from="J0" to="n7" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3966.878,8077.04 -3928.87,8029.39">
        <param key="womd_lane_id" value="267"/>
    </edge>
    <edge id="268" from="J0" to="n8" priority="2" numLanes="1" speed="20.117" width="3.398" spreadType="center" disallow="pedestrian" shape="-3969.535,8074.921 -3931.526,8027.271">
        <param key="womd_lane_id" value="268"/>
    </edge>
    <edge id="269" from="n9" to="J0" priority="2" numLanes="1" speed="11.176" width="3.398" spreadType="center" disallow="pedestrian" shape="-3891.181,8149.743 -3953.967,8105.219">
        <param key="womd_lane_id" value="269"/>
    </edge>
    <edge id="270" from="J0" to="n10" priority="2" numLanes="1" speed="11.176" width="3.398" spreadType="center" disallow="pedestrian" shape="-3952.001,8102.447 -3889.215,8146.971">
        <param key="womd_lane_id" value="270"/>
    </edge>
    <edge id="271" from="n11" to="J0" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-4023.109,8147.033 -3981.585,8099.873">
        <param key="womd_lane_id" value="271"/>
    </edge>
    <edge id="272" from="n12" to="J0" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-4025.659,8144.787 -3984.135,8097.627">
        <param key="womd_lane_id" value="272"/>
    </edge>
    <edge id="273" from="n13" to="J0" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-4028.21,8142.541 -3986.686,8095.381">
        <param key="womd_lane_id" value="273"/>
    </edge>
    <edge id="274" from="n14" to="J0" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-4030.761,8140.296 -3989.236,8093.135">
        <param key="womd_lane_id" value="274"/>
    </edge>
    <edge id="275" from="J0" to="n15" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-3979.034,8102.118 -4020.558,8149.279">
        <param key="womd_lane_id" value="275"/>
    </edge>
    <edge id="276" from="J0" to="n16" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-3976.483,8104.364 -4018.008,8151.524">
        <param key="womd_lane_id" value="276"/>
    </edge>
    <edge id="277" from="J0" to="n17" priority="2" numLanes="1" speed="15.646" width="3.398" spreadType="center" disallow="pedestrian" shape="-3973.933,8106.61 -4015.457,8153.77">
        <param key="womd_lane_id" value="277"/>
    </edge>
</edges>
