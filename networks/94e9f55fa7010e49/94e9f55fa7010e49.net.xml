<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="1644.27,-9013.36,1789.97,-8892.01" origBoundary="1644.26,-9013.37,1789.98,-8892.00" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="10.60" length="23.79" width="3.53" shape="1725.24,-8935.67 1723.81,-8937.04 1722.32,-8938.35 1721.16,-8939.27 1719.93,-8940.11 1718.63,-8940.84 1717.72,-8941.24 1716.78,-8941.55 1716.30,-8941.66 1715.32,-8941.81 1714.33,-8941.83 1713.83,-8941.80 1712.85,-8941.65 1711.90,-8941.39 1711.43,-8941.23 1710.51,-8940.85 1709.19,-8940.16 1707.93,-8939.38 1706.32,-8938.22 1704.77,-8936.98"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="15.65" length="36.00" width="3.53" shape="1725.24,-8935.67 1718.55,-8942.41 1712.31,-8948.90 1706.17,-8955.47 1700.47,-8961.78"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="15.65" length="35.78" width="3.53" shape="1727.74,-8938.17 1721.09,-8944.88 1714.88,-8951.32 1708.78,-8957.86 1703.11,-8964.12"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="11.17" length="9.73" width="3.53" shape="1727.74,-8938.17 1725.67,-8940.31 1724.03,-8942.18 1723.11,-8943.34 1722.52,-8944.14 1721.96,-8944.96 1721.54,-8945.63"/>
    </edge>
    <edge id=":J0_16" function="internal">
        <lane id=":J0_16_0" index="0" disallow="pedestrian" speed="11.17" length="23.01" width="3.53" shape="1721.54,-8945.63 1721.43,-8945.80 1720.95,-8946.67 1720.52,-8947.56 1720.15,-8948.48 1719.86,-8949.43 1719.65,-8950.40 1719.59,-8950.89 1719.54,-8951.88 1719.56,-8952.38 1719.61,-8952.87 1719.79,-8953.84 1719.93,-8954.32 1720.28,-8955.25 1720.48,-8955.70 1720.96,-8956.57 1721.50,-8957.40 1722.10,-8958.19 1722.74,-8958.94 1723.43,-8959.66 1724.87,-8961.02 1726.80,-8962.59 1727.99,-8963.47 1729.22,-8964.32"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="8.65" length="19.11" width="3.53" shape="1733.18,-8958.47 1731.99,-8957.62 1730.84,-8956.70 1729.78,-8955.68 1729.13,-8954.94 1728.57,-8954.14 1728.13,-8953.27 1727.96,-8952.81 1727.84,-8952.33 1727.76,-8951.85 1727.74,-8951.36 1727.76,-8950.87 1727.83,-8950.39 1728.09,-8949.44 1728.47,-8948.54 1728.95,-8947.68 1729.49,-8946.87 1730.39,-8945.70 1731.36,-8944.60 1732.72,-8943.18"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="13.41" length="35.64" width="3.53" shape="1733.18,-8958.47 1729.52,-8955.95 1725.88,-8953.37 1722.28,-8950.75 1718.71,-8948.08 1715.17,-8945.37 1711.67,-8942.62 1708.20,-8939.82 1704.77,-8936.98"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="13.41" length="36.00" width="3.53" shape="1731.20,-8961.40 1727.49,-8958.84 1723.82,-8956.24 1720.18,-8953.59 1716.58,-8950.90 1713.01,-8948.16 1709.47,-8945.38 1705.97,-8942.56 1702.50,-8939.69"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian" speed="12.50" length="9.13" width="3.53" shape="1731.20,-8961.40 1728.69,-8959.76 1726.54,-8958.49 1725.22,-8957.79 1724.32,-8957.35 1723.27,-8956.90"/>
    </edge>
    <edge id=":J0_17" function="internal">
        <lane id=":J0_17_0" index="0" disallow="pedestrian" speed="12.50" length="23.31" width="3.53" shape="1723.27,-8956.90 1722.49,-8956.57 1721.54,-8956.24 1720.59,-8955.96 1719.12,-8955.65 1717.63,-8955.51 1716.63,-8955.51 1716.14,-8955.54 1715.64,-8955.60 1714.66,-8955.78 1714.17,-8955.90 1713.22,-8956.19 1711.84,-8956.78 1710.96,-8957.24 1710.11,-8957.76 1709.28,-8958.32 1708.48,-8958.92 1706.96,-8960.21 1705.15,-8961.93 1703.11,-8964.12"/>
    </edge>
    <edge id=":J0_8" function="internal">
        <lane id=":J0_8_0" index="0" disallow="pedestrian" speed="10.30" length="21.72" width="3.53" shape="1708.40,-8968.82 1709.74,-8967.37 1710.81,-8966.35 1711.95,-8965.40 1712.75,-8964.82 1713.59,-8964.30 1714.03,-8964.07 1714.93,-8963.68 1715.88,-8963.39 1716.85,-8963.22 1717.83,-8963.18 1718.82,-8963.26 1719.79,-8963.45 1721.20,-8963.89 1722.56,-8964.48 1723.88,-8965.15 1725.58,-8966.16 1727.23,-8967.24"/>
    </edge>
    <edge id=":J0_9" function="internal">
        <lane id=":J0_9_0" index="0" disallow="pedestrian" speed="15.65" length="35.34" width="3.53" shape="1708.40,-8968.82 1714.07,-8962.54 1719.85,-8956.36 1726.06,-8949.90 1732.72,-8943.18"/>
    </edge>
    <edge id=":J0_10" function="internal">
        <lane id=":J0_10_0" index="0" disallow="pedestrian" speed="15.65" length="35.56" width="3.53" shape="1705.75,-8966.47 1711.38,-8960.24 1717.45,-8953.75 1723.62,-8947.34 1730.23,-8940.68"/>
    </edge>
    <edge id=":J0_11" function="internal">
        <lane id=":J0_11_0" index="0" disallow="pedestrian" speed="11.73" length="8.16" width="3.53" shape="1705.75,-8966.47 1707.36,-8964.58 1708.87,-8962.61 1709.96,-8960.95 1710.46,-8960.09 1710.56,-8959.90"/>
    </edge>
    <edge id=":J0_18" function="internal">
        <lane id=":J0_18_0" index="0" disallow="pedestrian" speed="11.73" length="24.10" width="3.53" shape="1710.56,-8959.90 1710.92,-8959.21 1711.33,-8958.31 1711.68,-8957.38 1711.96,-8956.43 1712.07,-8955.94 1712.23,-8954.96 1712.27,-8954.47 1712.28,-8953.48 1712.24,-8952.98 1712.18,-8952.49 1711.98,-8951.52 1711.85,-8951.04 1711.51,-8950.11 1711.10,-8949.20 1710.62,-8948.33 1710.09,-8947.49 1709.52,-8946.69 1708.26,-8945.15 1707.60,-8944.41 1706.56,-8943.34 1704.75,-8941.64 1702.50,-8939.69"/>
    </edge>
    <edge id=":J0_12" function="internal">
        <lane id=":J0_12_0" index="0" disallow="pedestrian" speed="9.37" length="20.16" width="3.53" shape="1697.96,-8945.11 1699.45,-8946.39 1700.53,-8947.40 1701.56,-8948.46 1702.52,-8949.58 1703.09,-8950.38 1703.35,-8950.80 1703.80,-8951.67 1704.13,-8952.59 1704.25,-8953.07 1704.32,-8953.56 1704.36,-8954.05 1704.35,-8954.54 1704.22,-8955.52 1703.95,-8956.46 1703.57,-8957.37 1703.12,-8958.24 1702.32,-8959.48 1701.42,-8960.65 1700.47,-8961.78"/>
    </edge>
    <edge id=":J0_13" function="internal">
        <lane id=":J0_13_0" index="0" disallow="pedestrian" speed="13.41" length="36.71" width="3.53" shape="1697.96,-8945.11 1701.40,-8947.95 1705.27,-8951.07 1708.78,-8953.82 1712.32,-8956.54 1716.29,-8959.51 1719.91,-8962.13 1723.55,-8964.71 1727.23,-8967.24"/>
    </edge>
    <edge id=":J0_14" function="internal">
        <lane id=":J0_14_0" index="0" disallow="pedestrian" speed="13.41" length="36.36" width="3.53" shape="1700.23,-8942.40 1703.69,-8945.25 1707.56,-8948.38 1711.09,-8951.15 1714.65,-8953.87 1718.24,-8956.55 1721.86,-8959.19 1725.52,-8961.78 1729.22,-8964.32"/>
    </edge>
    <edge id=":J0_15" function="internal">
        <lane id=":J0_15_0" index="0" disallow="pedestrian" speed="12.74" length="9.97" width="3.53" shape="1700.23,-8942.40 1702.56,-8944.27 1703.76,-8945.16 1704.99,-8946.01 1706.25,-8946.81 1707.11,-8947.31 1707.99,-8947.78 1708.45,-8948.00"/>
    </edge>
    <edge id=":J0_19" function="internal">
        <lane id=":J0_19_0" index="0" disallow="pedestrian" speed="12.74" length="24.89" width="3.53" shape="1708.45,-8948.00 1708.89,-8948.21 1709.81,-8948.60 1710.74,-8948.93 1712.19,-8949.32 1713.17,-8949.50 1714.16,-8949.59 1715.15,-8949.60 1715.65,-8949.58 1716.15,-8949.53 1717.13,-8949.38 1718.10,-8949.14 1719.05,-8948.83 1720.42,-8948.26 1721.31,-8947.81 1722.18,-8947.32 1723.84,-8946.22 1724.65,-8945.64 1725.82,-8944.71 1726.96,-8943.74 1728.07,-8942.75 1730.23,-8940.68"/>
    </edge>

    <edge id="59" from="n0" to="J0" priority="2" spreadType="center" shape="1666.20,-9011.01 1705.75,-8966.47">
        <lane id="59_0" index="0" disallow="pedestrian" speed="15.65" length="59.57" width="3.53" shape="1666.20,-9011.01 1705.75,-8966.47"/>
        <param key="womd_lane_id" value="59"/>
    </edge>
    <edge id="60" from="n1" to="J0" priority="2" spreadType="center" shape="1668.84,-9013.36 1708.40,-8968.82">
        <lane id="60_0" index="0" disallow="pedestrian" speed="15.65" length="59.57" width="3.53" shape="1668.84,-9013.36 1708.40,-8968.82"/>
        <param key="womd_lane_id" value="60"/>
    </edge>
    <edge id="61" from="J0" to="n2" priority="2" spreadType="center" shape="1703.11,-8964.12 1663.55,-9008.67">
        <lane id="61_0" index="0" disallow="pedestrian" speed="15.65" length="59.58" width="3.53" shape="1703.11,-8964.12 1663.55,-9008.67"/>
        <param key="womd_lane_id" value="61"/>
    </edge>
    <edge id="62" from="J0" to="n3" priority="2" spreadType="center" shape="1700.47,-8961.78 1660.91,-9006.32">
        <lane id="62_0" index="0" disallow="pedestrian" speed="15.65" length="59.57" width="3.53" shape="1700.47,-8961.78 1660.91,-9006.32"/>
        <param key="womd_lane_id" value="62"/>
    </edge>
    <edge id="63" from="n4" to="J0" priority="2" spreadType="center" shape="1787.99,-8999.95 1731.20,-8961.40">
        <lane id="63_0" index="0" disallow="pedestrian" speed="13.41" length="68.64" width="3.53" shape="1787.99,-8999.95 1731.20,-8961.40"/>
        <param key="womd_lane_id" value="63"/>
    </edge>
    <edge id="64" from="n5" to="J0" priority="2" spreadType="center" shape="1789.98,-8997.03 1733.18,-8958.47">
        <lane id="64_0" index="0" disallow="pedestrian" speed="13.41" length="68.65" width="3.53" shape="1789.98,-8997.03 1733.18,-8958.47"/>
        <param key="womd_lane_id" value="64"/>
    </edge>
    <edge id="65" from="J0" to="n6" priority="2" spreadType="center" shape="1729.22,-8964.32 1786.00,-9002.88">
        <lane id="65_0" index="0" disallow="pedestrian" speed="13.41" length="68.64" width="3.53" shape="1729.22,-8964.32 1786.00,-9002.88"/>
        <param key="womd_lane_id" value="65"/>
    </edge>
    <edge id="66" from="J0" to="n7" priority="2" spreadType="center" shape="1727.23,-8967.24 1784.02,-9005.80">
        <lane id="66_0" index="0" disallow="pedestrian" speed="13.41" length="68.64" width="3.53" shape="1727.23,-8967.24 1784.02,-9005.80"/>
        <param key="womd_lane_id" value="66"/>
    </edge>
    <edge id="67" from="n8" to="J0" priority="2" spreadType="center" shape="1769.40,-8896.73 1727.74,-8938.17">
        <lane id="67_0" index="0" disallow="pedestrian" speed="15.65" length="58.76" width="3.53" shape="1769.40,-8896.73 1727.74,-8938.17"/>
        <param key="womd_lane_id" value="67"/>
    </edge>
    <edge id="68" from="n9" to="J0" priority="2" spreadType="center" shape="1766.91,-8894.22 1725.24,-8935.67">
        <lane id="68_0" index="0" disallow="pedestrian" speed="15.65" length="58.77" width="3.53" shape="1766.91,-8894.22 1725.24,-8935.67"/>
        <param key="womd_lane_id" value="68"/>
    </edge>
    <edge id="69" from="J0" to="n10" priority="2" spreadType="center" shape="1730.23,-8940.68 1771.89,-8899.23">
        <lane id="69_0" index="0" disallow="pedestrian" speed="15.65" length="58.77" width="3.53" shape="1730.23,-8940.68 1771.89,-8899.23"/>
        <param key="womd_lane_id" value="69"/>
    </edge>
    <edge id="70" from="J0" to="n11" priority="2" spreadType="center" shape="1732.72,-8943.18 1774.39,-8901.74">
        <lane id="70_0" index="0" disallow="pedestrian" speed="15.65" length="58.77" width="3.53" shape="1732.72,-8943.18 1774.39,-8901.74"/>
        <param key="womd_lane_id" value="70"/>
    </edge>
    <edge id="71" from="n12" to="J0" priority="2" spreadType="center" shape="1646.54,-8897.42 1700.23,-8942.40">
        <lane id="71_0" index="0" disallow="pedestrian" speed="13.41" length="70.04" width="3.53" shape="1646.54,-8897.42 1700.23,-8942.40"/>
        <param key="womd_lane_id" value="71"/>
    </edge>
    <edge id="72" from="n13" to="J0" priority="2" spreadType="center" shape="1644.27,-8900.13 1697.96,-8945.11">
        <lane id="72_0" index="0" disallow="pedestrian" speed="13.41" length="70.04" width="3.53" shape="1644.27,-8900.13 1697.96,-8945.11"/>
        <param key="womd_lane_id" value="72"/>
    </edge>
    <edge id="73" from="J0" to="n14" priority="2" spreadType="center" shape="1702.50,-8939.69 1648.81,-8894.72">
        <lane id="73_0" index="0" disallow="pedestrian" speed="13.41" length="70.04" width="3.53" shape="1702.50,-8939.69 1648.81,-8894.72"/>
        <param key="womd_lane_id" value="73"/>
    </edge>
    <edge id="74" from="J0" to="n15" priority="2" spreadType="center" shape="1704.77,-8936.98 1651.08,-8892.01">
        <lane id="74_0" index="0" disallow="pedestrian" speed="13.41" length="70.04" width="3.53" shape="1704.77,-8936.98 1651.08,-8892.01"/>
        <param key="womd_lane_id" value="74"/>
    </edge>

    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="0.90"  state="gggGrrrrgggGrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="1.50"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="3.70"  state="rrrrgggGrrrrgggG"/>
    </tlLogic>

    <junction id="J0" type="traffic_light" x="1716.25" y="-8952.16" incLanes="68_0 67_0 64_0 63_0 60_0 59_0 72_0 71_0" intLanes=":J0_0_0 :J0_1_0 :J0_2_0 :J0_16_0 :J0_4_0 :J0_5_0 :J0_6_0 :J0_17_0 :J0_8_0 :J0_9_0 :J0_10_0 :J0_18_0 :J0_12_0 :J0_13_0 :J0_14_0 :J0_19_0" shape="1716.24,-8952.17 1716.26,-8952.17 1716.26,-8952.15 1716.24,-8952.15" customShape="1">
        <request index="0"  response="0000000000000000" foes="0000000000100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100001100000" cont="0"/>
        <request index="2"  response="1110000010000000" foes="1110100011100000" cont="0"/>
        <request index="3"  response="1100011011100000" foes="1100011011100000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0000001000000000" cont="0"/>
        <request index="5"  response="0000001000001111" foes="1000011000001111" cont="0"/>
        <request index="6"  response="0000101000001110" foes="1000111000001110" cont="0"/>
        <request index="7"  response="0110111000001100" foes="0110111000001100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="0110000011111000" cont="0"/>
        <request index="10" response="1000000011100000" foes="1110000011101000" cont="0"/>
        <request index="11" response="1110000011000110" foes="1110000011000110" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000000000000010" cont="0"/>
        <request index="13" response="0000111100000010" foes="0000111110000110" cont="0"/>
        <request index="14" response="0000111000001010" foes="0000111010001110" cont="0"/>
        <request index="15" response="0000110001101110" foes="0000110001101110" cont="1"/>
    </junction>
    <junction id="n0" type="dead_end" x="1666.20" y="-9011.01" incLanes="" intLanes="" shape="1666.18,-9011.02 1666.20,-9011.02 1666.20,-9011.00 1666.18,-9011.00" customShape="1"/>
    <junction id="n1" type="dead_end" x="1668.84" y="-9013.36" incLanes="" intLanes="" shape="1668.83,-9013.37 1668.85,-9013.37 1668.85,-9013.35 1668.83,-9013.35" customShape="1"/>
    <junction id="n10" type="dead_end" x="1771.89" y="-8899.23" incLanes="69_0" intLanes="" shape="1771.88,-8899.24 1771.90,-8899.24 1771.90,-8899.22 1771.88,-8899.22" customShape="1"/>
    <junction id="n11" type="dead_end" x="1774.39" y="-8901.74" incLanes="70_0" intLanes="" shape="1774.38,-8901.75 1774.40,-8901.75 1774.40,-8901.73 1774.38,-8901.73" customShape="1"/>
    <junction id="n12" type="dead_end" x="1646.54" y="-8897.42" incLanes="" intLanes="" shape="1646.53,-8897.44 1646.55,-8897.44 1646.55,-8897.41 1646.53,-8897.41" customShape="1"/>
    <junction id="n13" type="dead_end" x="1644.27" y="-8900.13" incLanes="" intLanes="" shape="1644.26,-8900.14 1644.28,-8900.14 1644.28,-8900.12 1644.26,-8900.12" customShape="1"/>
    <junction id="n14" type="dead_end" x="1648.81" y="-8894.72" incLanes="73_0" intLanes="" shape="1648.80,-8894.73 1648.82,-8894.73 1648.82,-8894.71 1648.80,-8894.71" customShape="1"/>
    <junction id="n15" type="dead_end" x="1651.08" y="-8892.01" incLanes="74_0" intLanes="" shape="1651.07,-8892.02 1651.09,-8892.02 1651.09,-8892.00 1651.07,-8892.00" customShape="1"/>
    <junction id="n2" type="dead_end" x="1663.55" y="-9008.67" incLanes="61_0" intLanes="" shape="1663.54,-9008.68 1663.56,-9008.68 1663.56,-9008.66 1663.54,-9008.66" customShape="1"/>
    <junction id="n3" type="dead_end" x="1660.91" y="-9006.32" incLanes="62_0" intLanes="" shape="1660.90,-9006.33 1660.92,-9006.33 1660.92,-9006.31 1660.90,-9006.31" customShape="1"/>
    <junction id="n4" type="dead_end" x="1787.99" y="-8999.95" incLanes="" intLanes="" shape="1787.98,-8999.96 1788.00,-8999.96 1788.00,-8999.94 1787.98,-8999.94" customShape="1"/>
    <junction id="n5" type="dead_end" x="1789.98" y="-8997.03" incLanes="" intLanes="" shape="1789.96,-8997.04 1789.98,-8997.04 1789.98,-8997.02 1789.96,-8997.02" customShape="1"/>
    <junction id="n6" type="dead_end" x="1786.00" y="-9002.88" incLanes="65_0" intLanes="" shape="1786.00,-9002.89 1786.02,-9002.89 1786.02,-9002.87 1786.00,-9002.87" customShape="1"/>
    <junction id="n7" type="dead_end" x="1784.02" y="-9005.80" incLanes="66_0" intLanes="" shape="1784.01,-9005.81 1784.03,-9005.81 1784.03,-9005.79 1784.01,-9005.79" customShape="1"/>
    <junction id="n8" type="dead_end" x="1769.40" y="-8896.73" incLanes="" intLanes="" shape="1769.39,-8896.74 1769.41,-8896.74 1769.41,-8896.72 1769.39,-8896.72" customShape="1"/>
    <junction id="n9" type="dead_end" x="1766.91" y="-8894.22" incLanes="" intLanes="" shape="1766.90,-8894.23 1766.92,-8894.23 1766.92,-8894.21 1766.90,-8894.21" customShape="1"/>

    <junction id=":J0_16_0" type="internal" x="1721.54" y="-8945.63" incLanes=":J0_3_0 59_0 60_0" intLanes=":J0_5_0 :J0_6_0 :J0_7_0 :J0_9_0 :J0_10_0 :J0_14_0 :J0_15_0"/>
    <junction id=":J0_17_0" type="internal" x="1723.27" y="-8956.90" incLanes=":J0_7_0 71_0 72_0" intLanes=":J0_2_0 :J0_3_0 :J0_9_0 :J0_10_0 :J0_11_0 :J0_13_0 :J0_14_0"/>
    <junction id=":J0_18_0" type="internal" x="1710.56" y="-8959.90" incLanes=":J0_11_0 67_0 68_0" intLanes=":J0_1_0 :J0_2_0 :J0_6_0 :J0_7_0 :J0_13_0 :J0_14_0 :J0_15_0"/>
    <junction id=":J0_19_0" type="internal" x="1708.45" y="-8948.00" incLanes=":J0_15_0 63_0 64_0" intLanes=":J0_1_0 :J0_2_0 :J0_3_0 :J0_5_0 :J0_6_0 :J0_10_0 :J0_11_0"/>

    <connection from="59" to="69" fromLane="0" toLane="0" shape="1705.75,-8966.47 1711.38,-8960.24 1717.45,-8953.75 1723.62,-8947.34 1730.23,-8940.68" via=":J0_10_0" tl="J0" linkIndex="1" dir="s" state="o"/>
    <connection from="59" to="73" fromLane="0" toLane="0" shape="1705.75,-8966.47 1707.36,-8964.58 1708.87,-8962.61 1709.96,-8960.95 1710.46,-8960.09 1710.92,-8959.21 1711.33,-8958.31 1711.68,-8957.38 1711.96,-8956.43 1712.07,-8955.94 1712.23,-8954.96 1712.27,-8954.47 1712.28,-8953.48 1712.24,-8952.98 1712.18,-8952.49 1711.98,-8951.52 1711.85,-8951.04 1711.51,-8950.11 1711.10,-8949.20 1710.62,-8948.33 1710.09,-8947.49 1709.52,-8946.69 1708.26,-8945.15 1707.60,-8944.41 1706.56,-8943.34 1704.75,-8941.64 1702.50,-8939.69" via=":J0_11_0" tl="J0" linkIndex="0" dir="l" state="o"/>
    <connection from="60" to="66" fromLane="0" toLane="0" shape="1708.40,-8968.82 1709.74,-8967.37 1710.81,-8966.35 1711.95,-8965.40 1712.75,-8964.82 1713.59,-8964.30 1714.03,-8964.07 1714.93,-8963.68 1715.88,-8963.39 1716.85,-8963.22 1717.83,-8963.18 1718.82,-8963.26 1719.79,-8963.45 1721.20,-8963.89 1722.56,-8964.48 1723.88,-8965.15 1725.58,-8966.16 1727.23,-8967.24" via=":J0_8_0" tl="J0" linkIndex="3" dir="r" state="O"/>
    <connection from="60" to="70" fromLane="0" toLane="0" shape="1708.40,-8968.82 1714.07,-8962.54 1719.85,-8956.36 1726.06,-8949.90 1732.72,-8943.18" via=":J0_9_0" tl="J0" linkIndex="2" dir="s" state="O"/>
    <connection from="63" to="73" fromLane="0" toLane="0" shape="1731.20,-8961.40 1727.49,-8958.84 1723.82,-8956.24 1720.18,-8953.59 1716.58,-8950.90 1713.01,-8948.16 1709.47,-8945.38 1705.97,-8942.56 1702.50,-8939.69" via=":J0_6_0" tl="J0" linkIndex="5" dir="s" state="o"/>
    <connection from="63" to="61" fromLane="0" toLane="0" shape="1731.20,-8961.40 1728.69,-8959.76 1726.54,-8958.49 1725.22,-8957.79 1724.32,-8957.35 1722.49,-8956.57 1721.54,-8956.24 1720.59,-8955.96 1719.12,-8955.65 1717.63,-8955.51 1716.63,-8955.51 1716.14,-8955.54 1715.64,-8955.60 1714.66,-8955.78 1714.17,-8955.90 1713.22,-8956.19 1711.84,-8956.78 1710.96,-8957.24 1710.11,-8957.76 1709.28,-8958.32 1708.48,-8958.92 1706.96,-8960.21 1705.15,-8961.93 1703.11,-8964.12" via=":J0_7_0" tl="J0" linkIndex="4" dir="L" state="o"/>
    <connection from="64" to="70" fromLane="0" toLane="0" shape="1733.18,-8958.47 1731.99,-8957.62 1730.84,-8956.70 1729.78,-8955.68 1729.13,-8954.94 1728.57,-8954.14 1728.13,-8953.27 1727.96,-8952.81 1727.84,-8952.33 1727.76,-8951.85 1727.74,-8951.36 1727.76,-8950.87 1727.83,-8950.39 1728.09,-8949.44 1728.47,-8948.54 1728.95,-8947.68 1729.49,-8946.87 1730.39,-8945.70 1731.36,-8944.60 1732.72,-8943.18" via=":J0_4_0" tl="J0" linkIndex="7" dir="r" state="o"/>
    <connection from="64" to="74" fromLane="0" toLane="0" shape="1733.18,-8958.47 1729.52,-8955.95 1725.88,-8953.37 1722.28,-8950.75 1718.71,-8948.08 1715.17,-8945.37 1711.67,-8942.62 1708.20,-8939.82 1704.77,-8936.98" via=":J0_5_0" tl="J0" linkIndex="6" dir="s" state="o"/>
    <connection from="67" to="61" fromLane="0" toLane="0" shape="1727.74,-8938.17 1721.09,-8944.88 1714.88,-8951.32 1708.78,-8957.86 1703.11,-8964.12" via=":J0_2_0" tl="J0" linkIndex="9" dir="s" state="o"/>
    <connection from="67" to="65" fromLane="0" toLane="0" shape="1727.74,-8938.17 1725.67,-8940.31 1724.03,-8942.18 1723.11,-8943.34 1722.52,-8944.14 1721.96,-8944.96 1721.43,-8945.80 1720.95,-8946.67 1720.52,-8947.56 1720.15,-8948.48 1719.86,-8949.43 1719.65,-8950.40 1719.59,-8950.89 1719.54,-8951.88 1719.56,-8952.38 1719.61,-8952.87 1719.79,-8953.84 1719.93,-8954.32 1720.28,-8955.25 1720.48,-8955.70 1720.96,-8956.57 1721.50,-8957.40 1722.10,-8958.19 1722.74,-8958.94 1723.43,-8959.66 1724.87,-8961.02 1726.80,-8962.59 1727.99,-8963.47 1729.22,-8964.32" via=":J0_3_0" tl="J0" linkIndex="8" dir="l" state="o"/>
    <connection from="68" to="74" fromLane="0" toLane="0" shape="1725.24,-8935.67 1723.81,-8937.04 1722.32,-8938.35 1721.16,-8939.27 1719.93,-8940.11 1718.63,-8940.84 1717.72,-8941.24 1716.78,-8941.55 1716.30,-8941.66 1715.32,-8941.81 1714.33,-8941.83 1713.83,-8941.80 1712.85,-8941.65 1711.90,-8941.39 1711.43,-8941.23 1710.51,-8940.85 1709.19,-8940.16 1707.93,-8939.38 1706.32,-8938.22 1704.77,-8936.98" via=":J0_0_0" tl="J0" linkIndex="11" dir="r" state="O"/>
    <connection from="68" to="62" fromLane="0" toLane="0" shape="1725.24,-8935.67 1718.55,-8942.41 1712.31,-8948.90 1706.17,-8955.47 1700.47,-8961.78" via=":J0_1_0" tl="J0" linkIndex="10" dir="s" state="O"/>
    <connection from="71" to="65" fromLane="0" toLane="0" shape="1700.23,-8942.40 1703.69,-8945.25 1707.56,-8948.38 1711.09,-8951.15 1714.65,-8953.87 1718.24,-8956.55 1721.86,-8959.19 1725.52,-8961.78 1729.22,-8964.32" via=":J0_14_0" tl="J0" linkIndex="13" dir="s" state="o"/>
    <connection from="71" to="69" fromLane="0" toLane="0" shape="1700.23,-8942.40 1702.56,-8944.27 1703.76,-8945.16 1704.99,-8946.01 1706.25,-8946.81 1707.11,-8947.31 1707.99,-8947.78 1708.89,-8948.21 1709.81,-8948.60 1710.74,-8948.93 1712.19,-8949.32 1713.17,-8949.50 1714.16,-8949.59 1715.15,-8949.60 1715.65,-8949.58 1716.15,-8949.53 1717.13,-8949.38 1718.10,-8949.14 1719.05,-8948.83 1720.42,-8948.26 1721.31,-8947.81 1722.18,-8947.32 1723.84,-8946.22 1724.65,-8945.64 1725.82,-8944.71 1726.96,-8943.74 1728.07,-8942.75 1730.23,-8940.68" via=":J0_15_0" tl="J0" linkIndex="12" dir="L" state="o"/>
    <connection from="72" to="62" fromLane="0" toLane="0" shape="1697.96,-8945.11 1699.45,-8946.39 1700.53,-8947.40 1701.56,-8948.46 1702.52,-8949.58 1703.09,-8950.38 1703.35,-8950.80 1703.80,-8951.67 1704.13,-8952.59 1704.25,-8953.07 1704.32,-8953.56 1704.36,-8954.05 1704.35,-8954.54 1704.22,-8955.52 1703.95,-8956.46 1703.57,-8957.37 1703.12,-8958.24 1702.32,-8959.48 1701.42,-8960.65 1700.47,-8961.78" via=":J0_12_0" tl="J0" linkIndex="15" dir="r" state="o"/>
    <connection from="72" to="66" fromLane="0" toLane="0" shape="1697.96,-8945.11 1701.40,-8947.95 1705.27,-8951.07 1708.78,-8953.82 1712.32,-8956.54 1716.29,-8959.51 1719.91,-8962.13 1723.55,-8964.71 1727.23,-8967.24" via=":J0_13_0" tl="J0" linkIndex="14" dir="s" state="o"/>

    <connection from=":J0_0" to="74" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_1" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2" to="61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3" to="65" fromLane="0" toLane="0" via=":J0_16_0" dir="l" state="m"/>
    <connection from=":J0_16" to="65" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_4" to="70" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_5" to="74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_6" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_7" to="61" fromLane="0" toLane="0" via=":J0_17_0" dir="L" state="m"/>
    <connection from=":J0_17" to="61" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":J0_8" to="66" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_9" to="70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_10" to="69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_11" to="73" fromLane="0" toLane="0" via=":J0_18_0" dir="l" state="m"/>
    <connection from=":J0_18" to="73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_12" to="62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_13" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_14" to="65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_15" to="69" fromLane="0" toLane="0" via=":J0_19_0" dir="L" state="m"/>
    <connection from=":J0_19" to="69" fromLane="0" toLane="0" dir="L" state="M"/>

</net>
