<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="83" from="n0" to="J0" priority="1" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7538.741,6333.675 -7501.71,6387">
        <param key="womd_lane_id" value="83"/>
    </edge>
    <edge id="84" from="J0" to="n1" priority="2" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7504.682,6389.063 -7541.713,6335.739">
        <param key="womd_lane_id" value="84"/>
    </edge>
    <edge id="85" from="n2" to="J0" priority="2" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7424.555,6376.219 -7483.052,6398.679">
        <param key="womd_lane_id" value="85"/>
    </edge>
    <edge id="86" from="J0" to="n3" priority="2" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7484.349,6395.301 -7425.852,6372.841">
        <param key="womd_lane_id" value="86"/>
    </edge>
    <edge id="87" from="n4" to="J0" priority="1" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7441.547,6472.322 -7486.561,6413.872">
        <param key="womd_lane_id" value="87"/>
    </edge>
    <edge id="88" from="J0" to="n5" priority="2" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7483.694,6411.664 -7438.68,6470.114">
        <param key="womd_lane_id" value="88"/>
    </edge>
    <edge id="89" from="n6" to="J0" priority="2" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7558.684,6426.832 -7504.758,6403.601">
        <param key="womd_lane_id" value="89"/>
    </edge>
    <edge id="90" from="J0" to="n7" priority="2" numLanes="1" speed="13.411" width="3.618" spreadType="center" disallow="pedestrian" shape="-7503.326,6406.924 -7557.253,6430.155">
        <param key="womd_lane_id" value="90"/>
    </edge>
</edges>
