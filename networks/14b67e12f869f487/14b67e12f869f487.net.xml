<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="8562.94,2007.18,8726.00,2159.96" origBoundary="8562.93,2007.17,8726.01,2159.97" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="11.18" length="29.20" width="3.36" shape="8655.44,2091.60 8652.10,2090.69 8648.76,2089.74 8642.14,2087.72 8635.08,2085.40 8627.61,2082.78"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="11.18" length="29.18" width="3.36" shape="8655.44,2091.60 8653.54,2091.05 8651.68,2090.38 8650.76,2090.00 8649.87,2089.57 8648.58,2088.85 8647.37,2087.99 8646.62,2087.34 8646.27,2086.99 8645.62,2086.25 8645.33,2085.85 8645.05,2085.44 8644.56,2084.58 8644.35,2084.13 8643.99,2083.21 8643.59,2081.78 8643.34,2080.32 8643.20,2078.84 8643.15,2076.86 8643.21,2074.88 8643.38,2072.42 8643.72,2068.97"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="10.31" length="21.43" width="3.36" shape="8647.06,2069.33 8646.88,2071.32 8646.80,2072.81 8646.80,2074.30 8646.91,2075.80 8647.16,2077.27 8647.43,2078.23 8647.80,2079.15 8648.28,2080.02 8648.87,2080.83 8649.56,2081.55 8650.32,2082.19 8650.72,2082.48 8651.57,2083.00 8652.46,2083.46 8653.83,2084.05 8655.24,2084.55 8657.16,2085.10"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="11.18" length="29.62" width="3.36" shape="8647.06,2069.33 8646.05,2078.16 8645.09,2085.50 8644.07,2092.34 8642.99,2098.66"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="10.54" length="29.93" width="3.36" shape="8647.06,2069.33 8646.67,2072.30 8646.21,2074.75 8645.71,2076.69 8645.41,2077.64 8645.06,2078.57 8644.44,2079.93 8643.94,2080.80 8643.66,2081.21 8643.05,2082.00 8642.71,2082.36 8641.96,2083.03 8641.56,2083.32 8641.14,2083.59 8640.25,2084.03 8639.78,2084.21 8638.82,2084.48 8638.33,2084.57 8637.34,2084.68 8635.84,2084.69 8634.85,2084.62 8633.86,2084.48 8631.90,2084.09 8629.98,2083.57 8627.61,2082.78"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="8.69" length="19.92" width="3.36" shape="8629.88,2076.46 8631.77,2077.10 8633.21,2077.50 8634.66,2077.82 8636.15,2078.01 8637.14,2078.04 8638.13,2077.95 8638.62,2077.85 8639.10,2077.71 8639.57,2077.54 8640.01,2077.31 8640.43,2077.04 8640.82,2076.73 8641.18,2076.39 8641.50,2076.01 8642.06,2075.18 8642.50,2074.29 8642.85,2073.36 8643.24,2071.92 8643.52,2070.45 8643.72,2068.97"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="11.18" length="28.62" width="3.36" shape="8629.88,2076.46 8637.33,2079.07 8644.36,2081.38 8650.98,2083.38 8654.30,2084.33 8657.16,2085.10"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian" speed="11.18" length="28.92" width="3.36" shape="8628.74,2079.62 8636.27,2082.26 8643.38,2084.59 8646.71,2085.62 8650.05,2086.62 8653.41,2087.57 8656.30,2088.35"/>
    </edge>
    <edge id=":J0_8" function="internal">
        <lane id=":J0_8_0" index="0" disallow="pedestrian" speed="11.18" length="27.15" width="3.36" shape="8628.74,2079.62 8631.52,2080.65 8633.36,2081.38 8635.16,2082.18 8636.92,2083.07 8638.20,2083.82 8639.41,2084.68 8640.52,2085.66 8641.18,2086.38 8641.49,2086.77 8642.04,2087.59 8642.28,2088.02 8642.70,2088.92 8642.87,2089.38 8643.14,2090.33 8643.40,2091.79 8643.50,2093.26 8643.48,2094.74 8643.30,2096.71 8642.99,2098.66"/>
    </edge>
    <edge id=":J0_9" function="internal">
        <lane id=":J0_9_0" index="0" disallow="pedestrian" speed="10.16" length="20.56" width="3.36" shape="8639.69,2098.05 8639.90,2096.60 8639.96,2095.62 8639.93,2094.64 8639.80,2093.67 8639.53,2092.73 8639.34,2092.28 8639.10,2091.85 8638.83,2091.44 8638.53,2091.06 8638.19,2090.71 8637.43,2090.08 8636.61,2089.56 8635.73,2089.12 8634.83,2088.73 8632.99,2088.06 8628.79,2086.73 8626.47,2085.95"/>
    </edge>
    <edge id=":J0_10" function="internal">
        <lane id=":J0_10_0" index="0" disallow="pedestrian" speed="11.18" length="29.36" width="3.36" shape="8639.69,2098.05 8640.78,2091.67 8641.80,2084.78 8642.76,2077.38 8643.72,2068.97"/>
    </edge>
    <edge id=":J0_11" function="internal">
        <lane id=":J0_11_0" index="0" disallow="pedestrian" speed="9.85" length="23.29" width="3.36" shape="8639.69,2098.05 8640.09,2096.11 8640.61,2094.20 8641.10,2092.80 8641.72,2091.45 8642.22,2090.59 8642.51,2090.18 8643.14,2089.42 8643.87,2088.75 8644.68,2088.19 8645.58,2087.76 8646.04,2087.60 8647.00,2087.36 8647.99,2087.22 8649.47,2087.18 8650.96,2087.29 8652.43,2087.49 8654.37,2087.88 8656.30,2088.35"/>
    </edge>
    <edge id=":J0_12" function="internal">
        <lane id=":J0_12_0" index="0" disallow="pedestrian" speed="7.96" length="14.81" width="3.36" shape="8654.58,2094.85 8651.24,2093.98 8649.30,2093.60 8648.32,2093.48 8647.82,2093.46 8646.84,2093.53 8646.36,2093.62 8645.89,2093.78 8645.45,2094.00 8645.04,2094.28 8644.67,2094.61 8644.36,2094.99 8644.08,2095.40 8643.85,2095.83 8643.47,2096.75 8643.20,2097.70 8642.99,2098.66"/>
    </edge>
    <edge id=":J0_13" function="internal">
        <lane id=":J0_13_0" index="0" disallow="pedestrian" speed="11.18" length="29.49" width="3.36" shape="8654.58,2094.85 8651.21,2093.93 8647.84,2092.97 8641.15,2090.93 8634.02,2088.59 8626.47,2085.95"/>
    </edge>

    <edge id="212" from="n0" to="J0" priority="2" spreadType="center" shape="8565.21,2056.80 8628.74,2079.62">
        <lane id="212_0" index="0" disallow="pedestrian" speed="11.18" length="67.50" width="3.36" shape="8565.21,2056.80 8628.74,2079.62"/>
        <param key="womd_lane_id" value="212"/>
    </edge>
    <edge id="213" from="n1" to="J0" priority="2" spreadType="center" shape="8566.35,2053.64 8629.88,2076.46">
        <lane id="213_0" index="0" disallow="pedestrian" speed="11.18" length="67.50" width="3.36" shape="8566.35,2053.64 8629.88,2076.46"/>
        <param key="womd_lane_id" value="213"/>
    </edge>
    <edge id="214" from="J0" to="n2" priority="2" spreadType="center" shape="8627.61,2082.78 8564.08,2059.96">
        <lane id="214_0" index="0" disallow="pedestrian" speed="11.18" length="67.50" width="3.36" shape="8627.61,2082.78 8564.08,2059.96"/>
        <param key="womd_lane_id" value="214"/>
    </edge>
    <edge id="215" from="J0" to="n3" priority="2" spreadType="center" shape="8626.47,2085.95 8562.94,2063.12">
        <lane id="215_0" index="0" disallow="pedestrian" speed="11.18" length="67.51" width="3.36" shape="8626.47,2085.95 8562.94,2063.12"/>
        <param key="womd_lane_id" value="215"/>
    </edge>
    <edge id="216" from="n4" to="J0" priority="2" spreadType="center" shape="8653.76,2007.54 8647.06,2069.33">
        <lane id="216_0" index="0" disallow="pedestrian" speed="11.18" length="62.15" width="3.36" shape="8653.76,2007.54 8647.06,2069.33"/>
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="217" from="J0" to="n5" priority="2" spreadType="center" shape="8643.72,2068.97 8650.42,2007.18">
        <lane id="217_0" index="0" disallow="pedestrian" speed="11.18" length="62.15" width="3.36" shape="8643.72,2068.97 8650.42,2007.18"/>
        <param key="womd_lane_id" value="217"/>
    </edge>
    <edge id="218" from="n6" to="J0" priority="2" spreadType="center" shape="8724.28,2109.77 8655.44,2091.60">
        <lane id="218_0" index="0" disallow="pedestrian" speed="11.18" length="71.20" width="3.36" shape="8724.28,2109.77 8655.44,2091.60"/>
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="219" from="n7" to="J0" priority="2" spreadType="center" shape="8723.43,2113.02 8654.58,2094.85">
        <lane id="219_0" index="0" disallow="pedestrian" speed="11.18" length="71.21" width="3.36" shape="8723.43,2113.02 8654.58,2094.85"/>
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="220" from="J0" to="n8" priority="2" spreadType="center" shape="8656.30,2088.35 8725.14,2106.52">
        <lane id="220_0" index="0" disallow="pedestrian" speed="11.18" length="71.20" width="3.36" shape="8656.30,2088.35 8725.14,2106.52"/>
        <param key="womd_lane_id" value="220"/>
    </edge>
    <edge id="221" from="J0" to="n9" priority="2" spreadType="center" shape="8657.16,2085.10 8726.00,2103.28">
        <lane id="221_0" index="0" disallow="pedestrian" speed="11.18" length="71.20" width="3.36" shape="8657.16,2085.10 8726.00,2103.28"/>
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="222" from="n10" to="J0" priority="2" spreadType="center" shape="8628.40,2159.36 8639.69,2098.05">
        <lane id="222_0" index="0" disallow="pedestrian" speed="11.18" length="62.34" width="3.36" shape="8628.40,2159.36 8639.69,2098.05"/>
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="223" from="J0" to="n11" priority="2" spreadType="center" shape="8642.99,2098.66 8631.70,2159.96">
        <lane id="223_0" index="0" disallow="pedestrian" speed="11.18" length="62.33" width="3.36" shape="8642.99,2098.66 8631.70,2159.96"/>
        <param key="womd_lane_id" value="223"/>
    </edge>

    <junction id="J0" type="allway_stop" x="8642.47" y="2084.98" incLanes="218_0 216_0 213_0 212_0 222_0 219_0" intLanes=":J0_0_0 :J0_1_0 :J0_2_0 :J0_3_0 :J0_4_0 :J0_5_0 :J0_6_0 :J0_7_0 :J0_8_0 :J0_9_0 :J0_10_0 :J0_11_0 :J0_12_0 :J0_13_0" shape="8642.46,2084.97 8642.48,2084.97 8642.48,2084.99 8642.46,2084.99" customShape="1">
        <request index="0"  response="00110100011000" foes="00110100011000" cont="0"/>
        <request index="1"  response="00110011111000" foes="00110011111000" cont="0"/>
        <request index="2"  response="00000001000000" foes="00000001000000" cont="0"/>
        <request index="3"  response="11100111000011" foes="11100111000011" cont="0"/>
        <request index="4"  response="00010111000011" foes="00010111000011" cont="0"/>
        <request index="5"  response="00010000000010" foes="00010000000010" cont="0"/>
        <request index="6"  response="00010000011110" foes="00010000011110" cont="0"/>
        <request index="7"  response="00110000011010" foes="00110000011010" cont="0"/>
        <request index="8"  response="11110000011001" foes="11110000011001" cont="0"/>
        <request index="9"  response="10000000000000" foes="10000000000000" cont="0"/>
        <request index="10" response="10000111110011" foes="10000111110011" cont="0"/>
        <request index="11" response="10000110001011" foes="10000110001011" cont="0"/>
        <request index="12" response="00000100001000" foes="00000100001000" cont="0"/>
        <request index="13" response="00111100001000" foes="00111100001000" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="8565.21" y="2056.80" incLanes="" intLanes="" shape="8565.20,2056.79 8565.22,2056.79 8565.22,2056.81 8565.20,2056.81" customShape="1"/>
    <junction id="n1" type="dead_end" x="8566.35" y="2053.64" incLanes="" intLanes="" shape="8566.34,2053.63 8566.36,2053.63 8566.36,2053.65 8566.34,2053.65" customShape="1"/>
    <junction id="n10" type="dead_end" x="8628.40" y="2159.36" incLanes="" intLanes="" shape="8628.39,2159.34 8628.41,2159.34 8628.41,2159.36 8628.39,2159.36" customShape="1"/>
    <junction id="n11" type="dead_end" x="8631.70" y="2159.96" incLanes="223_0" intLanes="" shape="8631.70,2159.95 8631.72,2159.95 8631.72,2159.97 8631.70,2159.97" customShape="1"/>
    <junction id="n2" type="dead_end" x="8564.08" y="2059.96" incLanes="214_0" intLanes="" shape="8564.07,2059.95 8564.09,2059.95 8564.09,2059.97 8564.07,2059.97" customShape="1"/>
    <junction id="n3" type="dead_end" x="8562.94" y="2063.12" incLanes="215_0" intLanes="" shape="8562.93,2063.11 8562.95,2063.11 8562.95,2063.13 8562.93,2063.13" customShape="1"/>
    <junction id="n4" type="dead_end" x="8653.76" y="2007.54" incLanes="" intLanes="" shape="8653.75,2007.54 8653.77,2007.54 8653.77,2007.55 8653.75,2007.55" customShape="1"/>
    <junction id="n5" type="dead_end" x="8650.42" y="2007.18" incLanes="217_0" intLanes="" shape="8650.41,2007.17 8650.43,2007.17 8650.43,2007.19 8650.41,2007.19" customShape="1"/>
    <junction id="n6" type="dead_end" x="8724.28" y="2109.77" incLanes="" intLanes="" shape="8724.27,2109.76 8724.29,2109.76 8724.29,2109.78 8724.27,2109.78" customShape="1"/>
    <junction id="n7" type="dead_end" x="8723.43" y="2113.02" incLanes="" intLanes="" shape="8723.42,2113.01 8723.44,2113.01 8723.44,2113.03 8723.42,2113.03" customShape="1"/>
    <junction id="n8" type="dead_end" x="8725.14" y="2106.52" incLanes="220_0" intLanes="" shape="8725.13,2106.51 8725.15,2106.51 8725.15,2106.53 8725.13,2106.53" customShape="1"/>
    <junction id="n9" type="dead_end" x="8726.00" y="2103.28" incLanes="221_0" intLanes="" shape="8725.99,2103.27 8726.01,2103.27 8726.01,2103.29 8725.99,2103.29" customShape="1"/>

    <connection from="212" to="220" fromLane="0" toLane="0" shape="8628.74,2079.62 8636.27,2082.26 8643.38,2084.59 8646.71,2085.62 8650.05,2086.62 8653.41,2087.57 8656.30,2088.35" via=":J0_7_0" dir="s" state="w"/>
    <connection from="212" to="223" fromLane="0" toLane="0" shape="8628.74,2079.62 8631.52,2080.65 8633.36,2081.38 8635.16,2082.18 8636.92,2083.07 8638.20,2083.82 8639.41,2084.68 8640.52,2085.66 8641.18,2086.38 8641.49,2086.77 8642.04,2087.59 8642.28,2088.02 8642.70,2088.92 8642.87,2089.38 8643.14,2090.33 8643.40,2091.79 8643.50,2093.26 8643.48,2094.74 8643.30,2096.71 8642.99,2098.66" via=":J0_8_0" dir="L" state="w"/>
    <connection from="213" to="217" fromLane="0" toLane="0" shape="8629.88,2076.46 8631.77,2077.10 8633.21,2077.50 8634.66,2077.82 8636.15,2078.01 8637.14,2078.04 8638.13,2077.95 8638.62,2077.85 8639.10,2077.71 8639.57,2077.54 8640.01,2077.31 8640.43,2077.04 8640.82,2076.73 8641.18,2076.39 8641.50,2076.01 8642.06,2075.18 8642.50,2074.29 8642.85,2073.36 8643.24,2071.92 8643.52,2070.45 8643.72,2068.97" via=":J0_5_0" dir="r" state="w"/>
    <connection from="213" to="221" fromLane="0" toLane="0" shape="8629.88,2076.46 8637.33,2079.07 8644.36,2081.38 8650.98,2083.38 8654.30,2084.33 8657.16,2085.10" via=":J0_6_0" dir="s" state="w"/>
    <connection from="216" to="221" fromLane="0" toLane="0" shape="8647.06,2069.33 8646.88,2071.32 8646.80,2072.81 8646.80,2074.30 8646.91,2075.80 8647.16,2077.27 8647.43,2078.23 8647.80,2079.15 8648.28,2080.02 8648.87,2080.83 8649.56,2081.55 8650.32,2082.19 8650.72,2082.48 8651.57,2083.00 8652.46,2083.46 8653.83,2084.05 8655.24,2084.55 8657.16,2085.10" via=":J0_2_0" dir="r" state="w"/>
    <connection from="216" to="223" fromLane="0" toLane="0" shape="8647.06,2069.33 8646.05,2078.16 8645.09,2085.50 8644.07,2092.34 8642.99,2098.66" via=":J0_3_0" dir="s" state="w"/>
    <connection from="216" to="214" fromLane="0" toLane="0" shape="8647.06,2069.33 8646.67,2072.30 8646.21,2074.75 8645.71,2076.69 8645.41,2077.64 8645.06,2078.57 8644.44,2079.93 8643.94,2080.80 8643.66,2081.21 8643.05,2082.00 8642.71,2082.36 8641.96,2083.03 8641.56,2083.32 8641.14,2083.59 8640.25,2084.03 8639.78,2084.21 8638.82,2084.48 8638.33,2084.57 8637.34,2084.68 8635.84,2084.69 8634.85,2084.62 8633.86,2084.48 8631.90,2084.09 8629.98,2083.57 8627.61,2082.78" via=":J0_4_0" dir="l" state="w"/>
    <connection from="218" to="214" fromLane="0" toLane="0" shape="8655.44,2091.60 8652.10,2090.69 8648.76,2089.74 8642.14,2087.72 8635.08,2085.40 8627.61,2082.78" via=":J0_0_0" dir="s" state="w"/>
    <connection from="218" to="217" fromLane="0" toLane="0" shape="8655.44,2091.60 8653.54,2091.05 8651.68,2090.38 8650.76,2090.00 8649.87,2089.57 8648.58,2088.85 8647.37,2087.99 8646.62,2087.34 8646.27,2086.99 8645.62,2086.25 8645.33,2085.85 8645.05,2085.44 8644.56,2084.58 8644.35,2084.13 8643.99,2083.21 8643.59,2081.78 8643.34,2080.32 8643.20,2078.84 8643.15,2076.86 8643.21,2074.88 8643.38,2072.42 8643.72,2068.97" via=":J0_1_0" dir="L" state="w"/>
    <connection from="219" to="223" fromLane="0" toLane="0" shape="8654.58,2094.85 8651.24,2093.98 8649.30,2093.60 8648.32,2093.48 8647.82,2093.46 8646.84,2093.53 8646.36,2093.62 8645.89,2093.78 8645.45,2094.00 8645.04,2094.28 8644.67,2094.61 8644.36,2094.99 8644.08,2095.40 8643.85,2095.83 8643.47,2096.75 8643.20,2097.70 8642.99,2098.66" via=":J0_12_0" dir="r" state="w"/>
    <connection from="219" to="215" fromLane="0" toLane="0" shape="8654.58,2094.85 8651.21,2093.93 8647.84,2092.97 8641.15,2090.93 8634.02,2088.59 8626.47,2085.95" via=":J0_13_0" dir="s" state="w"/>
    <connection from="222" to="215" fromLane="0" toLane="0" shape="8639.69,2098.05 8639.90,2096.60 8639.96,2095.62 8639.93,2094.64 8639.80,2093.67 8639.53,2092.73 8639.34,2092.28 8639.10,2091.85 8638.83,2091.44 8638.53,2091.06 8638.19,2090.71 8637.43,2090.08 8636.61,2089.56 8635.73,2089.12 8634.83,2088.73 8632.99,2088.06 8628.79,2086.73 8626.47,2085.95" via=":J0_9_0" dir="r" state="w"/>
    <connection from="222" to="217" fromLane="0" toLane="0" shape="8639.69,2098.05 8640.78,2091.67 8641.80,2084.78 8642.76,2077.38 8643.72,2068.97" via=":J0_10_0" dir="s" state="w"/>
    <connection from="222" to="220" fromLane="0" toLane="0" shape="8639.69,2098.05 8640.09,2096.11 8640.61,2094.20 8641.10,2092.80 8641.72,2091.45 8642.22,2090.59 8642.51,2090.18 8643.14,2089.42 8643.87,2088.75 8644.68,2088.19 8645.58,2087.76 8646.04,2087.60 8647.00,2087.36 8647.99,2087.22 8649.47,2087.18 8650.96,2087.29 8652.43,2087.49 8654.37,2087.88 8656.30,2088.35" via=":J0_11_0" dir="l" state="w"/>

    <connection from=":J0_0" to="214" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1" to="217" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":J0_2" to="221" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_3" to="223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4" to="214" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_5" to="217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_6" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_7" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_8" to="223" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":J0_9" to="215" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_10" to="217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_11" to="220" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_12" to="223" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_13" to="215" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
