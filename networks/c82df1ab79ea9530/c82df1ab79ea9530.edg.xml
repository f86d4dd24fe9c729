<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="264" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1729.469,5429.913 -1666.124,5456.767">
        <param key="womd_lane_id" value="264"/>
    </edge>
    <edge id="265" from="n1" to="J0" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1728.168,5426.846 -1664.824,5453.699">
        <param key="womd_lane_id" value="265"/>
    </edge>
    <edge id="266" from="J0" to="n2" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1667.425,5459.834 -1730.769,5432.98">
        <param key="womd_lane_id" value="266"/>
    </edge>
    <edge id="267" from="J0" to="n3" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1668.725,5462.901 -1732.069,5436.047">
        <param key="womd_lane_id" value="267"/>
    </edge>
    <edge id="268" from="n4" to="J0" priority="1" numLanes="1" speed="13.411" width="3.332" spreadType="center" disallow="pedestrian" shape="-1665.567,5370.862 -1651.421,5444.359">
        <param key="womd_lane_id" value="268"/>
    </edge>
    <edge id="269" from="J0" to="n5" priority="2" numLanes="1" speed="13.411" width="3.332" spreadType="center" disallow="pedestrian" shape="-1654.693,5444.989 -1668.838,5371.492">
        <param key="womd_lane_id" value="269"/>
    </edge>
    <edge id="270" from="n6" to="J0" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1582.701,5500.606 -1637.026,5473.638">
        <param key="womd_lane_id" value="270"/>
    </edge>
    <edge id="271" from="n7" to="J0" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1584.183,5503.59 -1638.507,5476.622">
        <param key="womd_lane_id" value="271"/>
    </edge>
    <edge id="272" from="J0" to="n8" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1635.544,5470.654 -1581.22,5497.622">
        <param key="womd_lane_id" value="272"/>
    </edge>
    <edge id="273" from="J0" to="n9" priority="2" numLanes="1" speed="11.176" width="3.332" spreadType="center" disallow="pedestrian" shape="-1634.063,5467.67 -1579.739,5494.638">
        <param key="womd_lane_id" value="273"/>
    </edge>
    <edge id="274" from="n10" to="J0" priority="1" numLanes="1" speed="13.411" width="3.332" spreadType="center" disallow="pedestrian" shape="-1632.104,5557.86 -1646.337,5487.363">
        <param key="womd_lane_id" value="274"/>
    </edge>
    <edge id="275" from="J0" to="n11" priority="2" numLanes="1" speed="13.411" width="3.332" spreadType="center" disallow="pedestrian" shape="-1643.072,5486.703 -1628.838,5557.2">
        <param key="womd_lane_id" value="275"/>
    </edge>
</edges>
