<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="288" from="n0" to="J0" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8663.205,-5226.096 -8737.356,-5226.8">
        <param key="womd_lane_id" value="288"/>
    </edge>
    <edge id="289" from="n1" to="J0" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8663.239,-5222.502 -8737.39,-5223.206">
        <param key="womd_lane_id" value="289"/>
    </edge>
    <edge id="290" from="J0" to="n2" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8737.322,-5230.394 -8663.171,-5229.69">
        <param key="womd_lane_id" value="290"/>
    </edge>
    <edge id="291" from="J1" to="n3" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8737.288,-5233.988 -8663.137,-5233.285">
        <param key="womd_lane_id" value="291"/>
    </edge>
    <edge id="292" from="n4" to="J0" priority="1" numLanes="1" speed="11.176" width="3.594" spreadType="center" disallow="pedestrian" shape="-8731.01,-5135.797 -8746.112,-5210.87">
        <param key="womd_lane_id" value="292"/>
    </edge>
    <edge id="293" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.594" spreadType="center" disallow="pedestrian" shape="-8742.588,-5211.579 -8727.487,-5136.506">
        <param key="womd_lane_id" value="293"/>
    </edge>
    <edge id="294" from="n6" to="J0" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8829.828,-5229.349 -8755.821,-5230.383">
        <param key="womd_lane_id" value="294"/>
    </edge>
    <edge id="295" from="n7" to="J1" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8829.878,-5232.943 -8755.871,-5233.977">
        <param key="womd_lane_id" value="295"/>
    </edge>
    <edge id="296" from="J0" to="n8" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8755.771,-5226.789 -8829.778,-5225.755">
        <param key="womd_lane_id" value="296"/>
    </edge>
    <edge id="297" from="J0" to="n9" priority="2" numLanes="1" speed="13.411" width="3.594" spreadType="center" disallow="pedestrian" shape="-8755.721,-5223.195 -8829.728,-5222.161">
        <param key="womd_lane_id" value="297"/>
    </edge>
</edges>
