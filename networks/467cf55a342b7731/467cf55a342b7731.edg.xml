<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="168" from="n0" to="J0" priority="2" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6313.224,-5772.224 -6265.768,-5741.263">
        <param key="womd_lane_id" value="168"/>
    </edge>
    <edge id="169" from="J0" to="n1" priority="2" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6267.741,-5738.239 -6315.198,-5769.199">
        <param key="womd_lane_id" value="169"/>
    </edge>
    <edge id="170" from="n2" to="J0" priority="1" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6228.516,-5818.13 -6251.091,-5745.895">
        <param key="womd_lane_id" value="170"/>
    </edge>
    <edge id="171" from="J0" to="n3" priority="2" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6254.538,-5746.972 -6231.963,-5819.207">
        <param key="womd_lane_id" value="171"/>
    </edge>
    <edge id="172" from="n4" to="J0" priority="2" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6202.35,-5692.127 -6250.296,-5726.384">
        <param key="womd_lane_id" value="172"/>
    </edge>
    <edge id="173" from="J0" to="n5" priority="2" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6248.197,-5729.322 -6200.251,-5695.066">
        <param key="womd_lane_id" value="173"/>
    </edge>
    <edge id="174" from="n6" to="J0" priority="1" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6274.613,-5668.945 -6261.005,-5724.244">
        <param key="womd_lane_id" value="174"/>
    </edge>
    <edge id="175" from="J0" to="n7" priority="2" numLanes="1" speed="13.411" width="3.611" spreadType="center" disallow="pedestrian" shape="-6257.498,-5723.381 -6271.106,-5668.082">
        <param key="womd_lane_id" value="175"/>
    </edge>
</edges>
