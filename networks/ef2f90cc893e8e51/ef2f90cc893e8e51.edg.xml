<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="184" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7569.496,-5556.95 -7556.987,-5500.66">
        <param key="womd_lane_id" value="184"/>
    </edge>
    <edge id="185" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7560.536,-5499.871 -7573.045,-5556.162">
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n2" to="J0" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7473.779,-5496.616 -7546.041,-5487.139">
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n3" to="J0" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7473.306,-5493.011 -7545.568,-5483.534">
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="J0" to="n4" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7546.514,-5490.744 -7474.252,-5500.221">
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7546.986,-5494.349 -7474.725,-5503.825">
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7559.271,-5418.136 -7558.092,-5473.145">
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="J0" to="n7" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7554.458,-5473.067 -7555.636,-5418.058">
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n8" to="J0" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7643.588,-5483.999 -7567.598,-5488.763">
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n9" to="J0" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7643.815,-5487.628 -7567.826,-5492.392">
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="J0" to="n10" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7567.371,-5485.135 -7643.36,-5480.371">
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="J0" to="n11" priority="2" numLanes="1" speed="11.176" width="3.636" spreadType="center" disallow="pedestrian" shape="-7567.143,-5481.506 -7643.133,-5476.742">
        <param key="womd_lane_id" value="195"/>
    </edge>
</edges>
