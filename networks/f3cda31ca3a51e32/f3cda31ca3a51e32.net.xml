<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-8423.75,8159.27,-8290.09,8288.66" origBoundary="-8423.76,8159.26,-8290.08,8288.67" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="8.96" length="19.02" width="3.62" shape="-8341.25,8239.46 -8342.80,8238.27 -8343.99,8237.42 -8345.22,8236.63 -8346.51,8235.94 -8347.40,8235.55 -8348.33,8235.26 -8349.30,8235.08 -8349.78,8235.06 -8350.27,8235.07 -8350.75,8235.13 -8351.23,8235.24 -8351.69,8235.39 -8352.58,8235.80 -8353.39,8236.34 -8354.14,8236.97 -8355.15,8238.02 -8356.07,8239.16 -8356.92,8240.35"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="11.18" length="27.77" width="3.62" shape="-8341.25,8239.46 -8344.38,8237.02 -8347.14,8234.92 -8349.94,8232.86 -8352.76,8230.84 -8355.61,8228.87 -8358.49,8226.93 -8361.40,8225.04 -8363.93,8223.46"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="11.06" length="8.36" width="3.62" shape="-8341.25,8239.46 -8343.15,8237.90 -8344.97,8236.25 -8346.34,8234.83 -8347.29,8233.70"/>
    </edge>
    <edge id=":J0_12" function="internal">
        <lane id=":J0_12_0" index="0" disallow="pedestrian" speed="11.06" length="18.19" width="3.62" shape="-8347.29,8233.70 -8348.13,8232.49 -8348.62,8231.64 -8348.84,8231.20 -8349.21,8230.29 -8349.36,8229.82 -8349.58,8228.86 -8349.69,8227.89 -8349.70,8227.40 -8349.65,8226.41 -8349.59,8225.93 -8349.39,8224.96 -8348.96,8223.55 -8348.40,8222.19 -8347.51,8220.44 -8346.50,8218.75 -8345.40,8217.11"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="9.83" length="20.76" width="3.62" shape="-8342.43,8219.19 -8343.52,8220.84 -8344.25,8222.12 -8344.89,8223.46 -8345.24,8224.39 -8345.51,8225.34 -8345.68,8226.31 -8345.72,8227.30 -8345.62,8228.28 -8345.38,8229.24 -8345.01,8230.16 -8344.53,8231.02 -8344.26,8231.44 -8343.67,8232.23 -8342.69,8233.34 -8341.63,8234.38 -8340.52,8235.37 -8339.00,8236.63"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="13.41" length="25.65" width="3.62" shape="-8342.43,8219.19 -8349.72,8229.74 -8356.92,8240.35"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="10.84" length="7.83" width="3.62" shape="-8342.43,8219.19 -8343.59,8220.78 -8344.82,8222.33 -8346.14,8223.79 -8347.22,8224.80 -8347.56,8225.07"/>
    </edge>
    <edge id=":J0_13" function="internal">
        <lane id=":J0_13_0" index="0" disallow="pedestrian" speed="10.84" length="17.82" width="3.62" shape="-8347.56,8225.07 -8348.38,8225.71 -8349.22,8226.24 -8349.65,8226.48 -8350.55,8226.88 -8351.02,8227.04 -8351.98,8227.28 -8352.95,8227.40 -8353.45,8227.42 -8354.43,8227.39 -8354.92,8227.33 -8355.89,8227.15 -8357.32,8226.75 -8358.70,8226.23 -8360.49,8225.41 -8362.23,8224.47 -8363.93,8223.46"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="9.59" length="19.82" width="3.62" shape="-8362.02,8220.38 -8360.31,8221.38 -8358.99,8222.07 -8357.63,8222.67 -8356.70,8223.00 -8355.74,8223.25 -8354.76,8223.41 -8353.78,8223.45 -8352.79,8223.35 -8351.83,8223.09 -8350.93,8222.70 -8350.07,8222.19 -8349.28,8221.60 -8348.55,8220.94 -8347.52,8219.86 -8346.58,8218.71 -8345.40,8217.11"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian" speed="11.18" length="28.19" width="3.62" shape="-8362.02,8220.38 -8359.09,8222.22 -8356.19,8224.11 -8353.32,8226.04 -8350.47,8228.02 -8347.66,8230.04 -8344.87,8232.09 -8342.11,8234.19 -8339.00,8236.63"/>
    </edge>
    <edge id=":J0_8" function="internal">
        <lane id=":J0_8_0" index="0" disallow="pedestrian" speed="10.29" length="8.83" width="3.62" shape="-8362.02,8220.38 -8359.95,8221.72 -8358.34,8222.87 -8356.81,8224.12 -8355.75,8225.16 -8355.15,8225.86"/>
    </edge>
    <edge id=":J0_14" function="internal">
        <lane id=":J0_14_0" index="0" disallow="pedestrian" speed="10.29" length="15.88" width="3.62" shape="-8355.15,8225.86 -8354.79,8226.29 -8354.24,8227.11 -8353.78,8227.98 -8353.59,8228.44 -8353.30,8229.39 -8353.15,8230.36 -8353.12,8230.86 -8353.16,8231.84 -8353.31,8232.82 -8353.42,8233.30 -8353.70,8234.25 -8354.23,8235.63 -8354.88,8236.97 -8355.85,8238.69 -8356.92,8240.35"/>
    </edge>
    <edge id=":J0_9" function="internal">
        <lane id=":J0_9_0" index="0" disallow="pedestrian" speed="8.96" length="18.46" width="3.62" shape="-8359.93,8238.33 -8359.12,8237.07 -8358.39,8235.76 -8357.77,8234.40 -8357.45,8233.46 -8357.23,8232.48 -8357.15,8231.49 -8357.18,8230.99 -8357.24,8230.50 -8357.36,8230.01 -8357.51,8229.54 -8357.71,8229.08 -8358.21,8228.22 -8358.83,8227.43 -8359.52,8226.71 -8360.26,8226.04 -8361.44,8225.12 -8362.66,8224.27 -8363.93,8223.46"/>
    </edge>
    <edge id=":J0_10" function="internal">
        <lane id=":J0_10_0" index="0" disallow="pedestrian" speed="13.41" length="25.72" width="3.62" shape="-8359.93,8238.33 -8352.71,8227.69 -8345.40,8217.11"/>
    </edge>
    <edge id=":J0_11" function="internal">
        <lane id=":J0_11_0" index="0" disallow="pedestrian" speed="10.28" length="7.27" width="3.62" shape="-8359.93,8238.33 -8358.78,8236.70 -8357.53,8235.14 -8356.51,8234.04 -8355.40,8233.04 -8355.17,8232.87"/>
    </edge>
    <edge id=":J0_15" function="internal">
        <lane id=":J0_15_0" index="0" disallow="pedestrian" speed="10.28" length="18.18" width="3.62" shape="-8355.17,8232.87 -8354.60,8232.44 -8354.18,8232.16 -8353.31,8231.69 -8352.38,8231.32 -8351.90,8231.18 -8350.92,8231.02 -8349.92,8230.99 -8349.42,8231.02 -8348.44,8231.18 -8347.95,8231.30 -8347.00,8231.60 -8345.62,8232.19 -8344.30,8232.90 -8342.61,8233.96 -8340.98,8235.11 -8339.00,8236.63"/>
    </edge>

    <edge id="267" from="n0" to="J0" priority="2" spreadType="center" shape="-8421.84,8183.47 -8362.02,8220.38">
        <lane id="267_0" index="0" disallow="pedestrian" speed="11.18" length="70.29" width="3.62" shape="-8421.84,8183.47 -8362.02,8220.38"/>
        <param key="womd_lane_id" value="267"/>
    </edge>
    <edge id="268" from="J0" to="n1" priority="2" spreadType="center" shape="-8363.93,8223.46 -8423.75,8186.55">
        <lane id="268_0" index="0" disallow="pedestrian" speed="11.18" length="70.29" width="3.62" shape="-8363.93,8223.46 -8423.75,8186.55"/>
        <param key="womd_lane_id" value="268"/>
    </edge>
    <edge id="269" from="n2" to="J0" priority="2" spreadType="center" shape="-8302.13,8161.34 -8342.43,8219.19">
        <lane id="269_0" index="0" disallow="pedestrian" speed="13.41" length="70.50" width="3.62" shape="-8302.13,8161.34 -8342.43,8219.19"/>
        <param key="womd_lane_id" value="269"/>
    </edge>
    <edge id="270" from="J0" to="n3" priority="2" spreadType="center" shape="-8345.40,8217.11 -8305.10,8159.27">
        <lane id="270_0" index="0" disallow="pedestrian" speed="13.41" length="70.50" width="3.62" shape="-8345.40,8217.11 -8305.10,8159.27"/>
        <param key="womd_lane_id" value="270"/>
    </edge>
    <edge id="271" from="n4" to="J0" priority="2" spreadType="center" shape="-8292.35,8278.36 -8341.25,8239.46">
        <lane id="271_0" index="0" disallow="pedestrian" speed="11.18" length="62.49" width="3.62" shape="-8292.35,8278.36 -8341.25,8239.46"/>
        <param key="womd_lane_id" value="271"/>
    </edge>
    <edge id="272" from="J0" to="n5" priority="2" spreadType="center" shape="-8339.00,8236.63 -8290.09,8275.52">
        <lane id="272_0" index="0" disallow="pedestrian" speed="11.18" length="62.49" width="3.62" shape="-8339.00,8236.63 -8290.09,8275.52"/>
        <param key="womd_lane_id" value="272"/>
    </edge>
    <edge id="273" from="n6" to="J0" priority="2" spreadType="center" shape="-8392.37,8286.64 -8359.93,8238.33">
        <lane id="273_0" index="0" disallow="pedestrian" speed="13.41" length="58.19" width="3.62" shape="-8392.37,8286.64 -8359.93,8238.33"/>
        <param key="womd_lane_id" value="273"/>
    </edge>
    <edge id="274" from="J0" to="n7" priority="2" spreadType="center" shape="-8356.92,8240.35 -8389.36,8288.66">
        <lane id="274_0" index="0" disallow="pedestrian" speed="13.41" length="58.19" width="3.62" shape="-8356.92,8240.35 -8389.36,8288.66"/>
        <param key="womd_lane_id" value="274"/>
    </edge>

    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="3.50"  state="gggrrrgggrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="1.50"  state="rrrrrrrrrrrr"/>
        <phase duration="1.10"  state="rrrgggrrrggg"/>
    </tlLogic>

    <junction id="J0" type="traffic_light" x="-8351.36" y="8229.36" incLanes="271_0 269_0 267_0 273_0" intLanes=":J0_0_0 :J0_1_0 :J0_12_0 :J0_3_0 :J0_4_0 :J0_13_0 :J0_6_0 :J0_7_0 :J0_14_0 :J0_9_0 :J0_10_0 :J0_15_0" shape="-8351.37,8229.35 -8351.35,8229.35 -8351.35,8229.37 -8351.37,8229.37" customShape="1">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110011110" cont="1"/>
    </junction>
    <junction id="n0" type="dead_end" x="-8421.84" y="8183.47" incLanes="" intLanes="" shape="-8421.85,8183.46 -8421.83,8183.46 -8421.83,8183.48 -8421.85,8183.48" customShape="1"/>
    <junction id="n1" type="dead_end" x="-8423.75" y="8186.55" incLanes="268_0" intLanes="" shape="-8423.76,8186.54 -8423.74,8186.54 -8423.74,8186.56 -8423.76,8186.56" customShape="1"/>
    <junction id="n2" type="dead_end" x="-8302.13" y="8161.34" incLanes="" intLanes="" shape="-8302.14,8161.33 -8302.12,8161.33 -8302.12,8161.35 -8302.14,8161.35" customShape="1"/>
    <junction id="n3" type="dead_end" x="-8305.10" y="8159.27" incLanes="270_0" intLanes="" shape="-8305.11,8159.26 -8305.09,8159.26 -8305.09,8159.28 -8305.11,8159.28" customShape="1"/>
    <junction id="n4" type="dead_end" x="-8292.35" y="8278.36" incLanes="" intLanes="" shape="-8292.36,8278.35 -8292.34,8278.35 -8292.34,8278.37 -8292.36,8278.37" customShape="1"/>
    <junction id="n5" type="dead_end" x="-8290.09" y="8275.52" incLanes="272_0" intLanes="" shape="-8290.10,8275.51 -8290.08,8275.51 -8290.08,8275.53 -8290.10,8275.53" customShape="1"/>
    <junction id="n6" type="dead_end" x="-8392.37" y="8286.64" incLanes="" intLanes="" shape="-8392.38,8286.62 -8392.36,8286.62 -8392.36,8286.64 -8392.38,8286.64" customShape="1"/>
    <junction id="n7" type="dead_end" x="-8389.36" y="8288.66" incLanes="274_0" intLanes="" shape="-8389.37,8288.65 -8389.35,8288.65 -8389.35,8288.67 -8389.37,8288.67" customShape="1"/>

    <junction id=":J0_12_0" type="internal" x="-8347.29" y="8233.70" incLanes=":J0_2_0 267_0" intLanes=":J0_4_0 :J0_5_0 :J0_6_0 :J0_7_0 :J0_10_0 :J0_11_0"/>
    <junction id=":J0_13_0" type="internal" x="-8347.56" y="8225.07" incLanes=":J0_5_0 273_0" intLanes=":J0_1_0 :J0_2_0 :J0_7_0 :J0_8_0 :J0_9_0 :J0_10_0"/>
    <junction id=":J0_14_0" type="internal" x="-8355.15" y="8225.86" incLanes=":J0_8_0 271_0" intLanes=":J0_0_0 :J0_1_0 :J0_4_0 :J0_5_0 :J0_10_0 :J0_11_0"/>
    <junction id=":J0_15_0" type="internal" x="-8355.17" y="8232.87" incLanes=":J0_11_0 269_0" intLanes=":J0_1_0 :J0_2_0 :J0_3_0 :J0_4_0 :J0_7_0 :J0_8_0"/>

    <connection from="267" to="270" fromLane="0" toLane="0" shape="-8362.02,8220.38 -8360.31,8221.38 -8358.99,8222.07 -8357.63,8222.67 -8356.70,8223.00 -8355.74,8223.25 -8354.76,8223.41 -8353.78,8223.45 -8352.79,8223.35 -8351.83,8223.09 -8350.93,8222.70 -8350.07,8222.19 -8349.28,8221.60 -8348.55,8220.94 -8347.52,8219.86 -8346.58,8218.71 -8345.40,8217.11" via=":J0_6_0" tl="J0" linkIndex="2" dir="r" state="o"/>
    <connection from="267" to="272" fromLane="0" toLane="0" shape="-8362.02,8220.38 -8359.09,8222.22 -8356.19,8224.11 -8353.32,8226.04 -8350.47,8228.02 -8347.66,8230.04 -8344.87,8232.09 -8342.11,8234.19 -8339.00,8236.63" via=":J0_7_0" tl="J0" linkIndex="1" dir="s" state="o"/>
    <connection from="267" to="274" fromLane="0" toLane="0" shape="-8362.02,8220.38 -8359.95,8221.72 -8358.34,8222.87 -8356.81,8224.12 -8355.75,8225.16 -8354.79,8226.29 -8354.24,8227.11 -8353.78,8227.98 -8353.59,8228.44 -8353.30,8229.39 -8353.15,8230.36 -8353.12,8230.86 -8353.16,8231.84 -8353.31,8232.82 -8353.42,8233.30 -8353.70,8234.25 -8354.23,8235.63 -8354.88,8236.97 -8355.85,8238.69 -8356.92,8240.35" via=":J0_8_0" tl="J0" linkIndex="0" dir="l" state="o"/>
    <connection from="269" to="272" fromLane="0" toLane="0" shape="-8342.43,8219.19 -8343.52,8220.84 -8344.25,8222.12 -8344.89,8223.46 -8345.24,8224.39 -8345.51,8225.34 -8345.68,8226.31 -8345.72,8227.30 -8345.62,8228.28 -8345.38,8229.24 -8345.01,8230.16 -8344.53,8231.02 -8344.26,8231.44 -8343.67,8232.23 -8342.69,8233.34 -8341.63,8234.38 -8340.52,8235.37 -8339.00,8236.63" via=":J0_3_0" tl="J0" linkIndex="5" dir="r" state="O"/>
    <connection from="269" to="274" fromLane="0" toLane="0" shape="-8342.43,8219.19 -8349.72,8229.74 -8356.92,8240.35" via=":J0_4_0" tl="J0" linkIndex="4" dir="s" state="O"/>
    <connection from="269" to="268" fromLane="0" toLane="0" shape="-8342.43,8219.19 -8343.59,8220.78 -8344.82,8222.33 -8346.14,8223.79 -8347.22,8224.80 -8348.38,8225.71 -8349.22,8226.24 -8349.65,8226.48 -8350.55,8226.88 -8351.02,8227.04 -8351.98,8227.28 -8352.95,8227.40 -8353.45,8227.42 -8354.43,8227.39 -8354.92,8227.33 -8355.89,8227.15 -8357.32,8226.75 -8358.70,8226.23 -8360.49,8225.41 -8362.23,8224.47 -8363.93,8223.46" via=":J0_5_0" tl="J0" linkIndex="3" dir="l" state="o"/>
    <connection from="271" to="274" fromLane="0" toLane="0" shape="-8341.25,8239.46 -8342.80,8238.27 -8343.99,8237.42 -8345.22,8236.63 -8346.51,8235.94 -8347.40,8235.55 -8348.33,8235.26 -8349.30,8235.08 -8349.78,8235.06 -8350.27,8235.07 -8350.75,8235.13 -8351.23,8235.24 -8351.69,8235.39 -8352.58,8235.80 -8353.39,8236.34 -8354.14,8236.97 -8355.15,8238.02 -8356.07,8239.16 -8356.92,8240.35" via=":J0_0_0" tl="J0" linkIndex="8" dir="r" state="o"/>
    <connection from="271" to="268" fromLane="0" toLane="0" shape="-8341.25,8239.46 -8344.38,8237.02 -8347.14,8234.92 -8349.94,8232.86 -8352.76,8230.84 -8355.61,8228.87 -8358.49,8226.93 -8361.40,8225.04 -8363.93,8223.46" via=":J0_1_0" tl="J0" linkIndex="7" dir="s" state="o"/>
    <connection from="271" to="270" fromLane="0" toLane="0" shape="-8341.25,8239.46 -8343.15,8237.90 -8344.97,8236.25 -8346.34,8234.83 -8347.29,8233.70 -8348.13,8232.49 -8348.62,8231.64 -8348.84,8231.20 -8349.21,8230.29 -8349.36,8229.82 -8349.58,8228.86 -8349.69,8227.89 -8349.70,8227.40 -8349.65,8226.41 -8349.59,8225.93 -8349.39,8224.96 -8348.96,8223.55 -8348.40,8222.19 -8347.51,8220.44 -8346.50,8218.75 -8345.40,8217.11" via=":J0_2_0" tl="J0" linkIndex="6" dir="l" state="o"/>
    <connection from="273" to="268" fromLane="0" toLane="0" shape="-8359.93,8238.33 -8359.12,8237.07 -8358.39,8235.76 -8357.77,8234.40 -8357.45,8233.46 -8357.23,8232.48 -8357.15,8231.49 -8357.18,8230.99 -8357.24,8230.50 -8357.36,8230.01 -8357.51,8229.54 -8357.71,8229.08 -8358.21,8228.22 -8358.83,8227.43 -8359.52,8226.71 -8360.26,8226.04 -8361.44,8225.12 -8362.66,8224.27 -8363.93,8223.46" via=":J0_9_0" tl="J0" linkIndex="11" dir="r" state="O"/>
    <connection from="273" to="270" fromLane="0" toLane="0" shape="-8359.93,8238.33 -8352.71,8227.69 -8345.40,8217.11" via=":J0_10_0" tl="J0" linkIndex="10" dir="s" state="O"/>
    <connection from="273" to="272" fromLane="0" toLane="0" shape="-8359.93,8238.33 -8358.78,8236.70 -8357.53,8235.14 -8356.51,8234.04 -8355.40,8233.04 -8354.60,8232.44 -8354.18,8232.16 -8353.31,8231.69 -8352.38,8231.32 -8351.90,8231.18 -8350.92,8231.02 -8349.92,8230.99 -8349.42,8231.02 -8348.44,8231.18 -8347.95,8231.30 -8347.00,8231.60 -8345.62,8232.19 -8344.30,8232.90 -8342.61,8233.96 -8340.98,8235.11 -8339.00,8236.63" via=":J0_11_0" tl="J0" linkIndex="9" dir="l" state="o"/>

    <connection from=":J0_0" to="274" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_1" to="268" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2" to="270" fromLane="0" toLane="0" via=":J0_12_0" dir="l" state="m"/>
    <connection from=":J0_12" to="270" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_3" to="272" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_4" to="274" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5" to="268" fromLane="0" toLane="0" via=":J0_13_0" dir="l" state="m"/>
    <connection from=":J0_13" to="268" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_6" to="270" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_7" to="272" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_8" to="274" fromLane="0" toLane="0" via=":J0_14_0" dir="l" state="m"/>
    <connection from=":J0_14" to="274" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_9" to="268" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_10" to="270" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_11" to="272" fromLane="0" toLane="0" via=":J0_15_0" dir="l" state="m"/>
    <connection from=":J0_15" to="272" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
