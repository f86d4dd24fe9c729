<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="8630.69,3221.01,8766.17,3342.02" origBoundary="8630.68,3221.00,8766.18,3342.03" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="13.41" length="17.31" width="3.45" shape="8688.57,3290.45 8682.02,3283.04 8677.17,3277.42"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="9.78" length="11.15" width="3.45" shape="8688.57,3290.45 8687.31,3288.94 8686.73,3288.15 8686.18,3287.34 8685.45,3286.06 8685.05,3285.16 8684.89,3284.70 8684.64,3283.75 8684.57,3283.26 8684.54,3282.77 8684.54,3282.28 8684.59,3281.80 8684.68,3281.31 8684.82,3280.84 8684.95,3280.52"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian" speed="9.78" length="14.87" width="3.45" shape="8684.95,3280.52 8685.00,3280.38 8685.45,3279.52 8685.72,3279.11 8686.34,3278.34 8687.39,3277.31 8688.53,3276.38 8690.15,3275.26 8691.82,3274.25 8693.98,3273.06 8696.60,3271.72"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="7.61" length="15.20" width="3.45" shape="8698.14,3274.80 8696.83,3275.47 8695.54,3276.18 8694.29,3276.96 8693.50,3277.54 8692.75,3278.18 8692.41,3278.53 8692.10,3278.90 8691.82,3279.31 8691.59,3279.74 8691.42,3280.20 8691.32,3280.68 8691.29,3281.17 8691.33,3281.66 8691.42,3282.14 8691.57,3282.60 8691.99,3283.49 8692.50,3284.32 8693.09,3285.11 8693.72,3285.86"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="11.28" length="23.88" width="3.45" shape="8698.14,3274.80 8695.50,3276.20 8690.33,3279.19 8688.57,3280.11 8687.66,3280.52 8686.73,3280.87 8685.77,3281.15 8684.79,3281.32 8683.80,3281.37 8682.81,3281.27 8681.85,3281.02 8680.94,3280.62 8680.08,3280.12 8679.67,3279.83 8678.90,3279.20 8678.18,3278.52 8677.17,3277.42"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="9.33" length="16.04" width="3.45" shape="8682.44,3272.97 8683.10,3273.69 8683.80,3274.35 8684.58,3274.94 8685.00,3275.18 8685.44,3275.40 8685.89,3275.57 8686.36,3275.69 8686.84,3275.76 8687.33,3275.78 8687.81,3275.76 8688.29,3275.69 8689.23,3275.44 8690.59,3274.91 8691.89,3274.26 8694.87,3272.62 8696.60,3271.72"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="13.41" length="17.13" width="3.45" shape="8682.44,3272.97 8687.23,3278.53 8693.72,3285.86"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="13.41" length="17.22" width="3.45" shape="8679.81,3275.19 8684.62,3280.78 8691.15,3288.15"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" disallow="pedestrian" speed="13.41" length="17.41" width="3.45" shape="8686.00,3292.74 8679.41,3285.29 8674.54,3279.64"/>
    </edge>

    <edge id="78" from="n0" to="J0" priority="2" spreadType="center" shape="8635.96,3223.23 8679.81,3275.19">
        <lane id="78_0" index="0" disallow="pedestrian" speed="13.41" length="67.99" width="3.45" shape="8635.96,3223.23 8679.81,3275.19"/>
        <param key="womd_lane_id" value="78"/>
    </edge>
    <edge id="79" from="n1" to="J0" priority="2" spreadType="center" shape="8638.59,3221.01 8682.44,3272.97">
        <lane id="79_0" index="0" disallow="pedestrian" speed="13.41" length="67.99" width="3.45" shape="8638.59,3221.01 8682.44,3272.97"/>
        <param key="womd_lane_id" value="79"/>
    </edge>
    <edge id="80" from="J0" to="n2" priority="2" spreadType="center" shape="8677.17,3277.42 8633.32,3225.46">
        <lane id="80_0" index="0" disallow="pedestrian" speed="13.41" length="67.99" width="3.45" shape="8677.17,3277.42 8633.32,3225.46"/>
        <param key="womd_lane_id" value="80"/>
    </edge>
    <edge id="81" from="J1" to="n3" priority="2" spreadType="center" shape="8674.54,3279.64 8630.69,3227.68">
        <lane id="81_0" index="0" disallow="pedestrian" speed="13.41" length="67.99" width="3.45" shape="8674.54,3279.64 8630.69,3227.68"/>
        <param key="womd_lane_id" value="81"/>
    </edge>
    <edge id="82" from="n4" to="J0" priority="1" spreadType="center" shape="8766.17,3240.79 8698.14,3274.80">
        <lane id="82_0" index="0" disallow="pedestrian" speed="11.18" length="76.06" width="3.45" shape="8766.17,3240.79 8698.14,3274.80"/>
        <param key="womd_lane_id" value="82"/>
    </edge>
    <edge id="83" from="J0" to="n5" priority="2" spreadType="center" shape="8696.60,3271.72 8764.62,3237.71">
        <lane id="83_0" index="0" disallow="pedestrian" speed="11.18" length="76.05" width="3.45" shape="8696.60,3271.72 8764.62,3237.71"/>
        <param key="womd_lane_id" value="83"/>
    </edge>
    <edge id="84" from="n6" to="J0" priority="2" spreadType="center" shape="8732.48,3339.72 8688.57,3290.45">
        <lane id="84_0" index="0" disallow="pedestrian" speed="13.41" length="66.00" width="3.45" shape="8732.48,3339.72 8688.57,3290.45"/>
        <param key="womd_lane_id" value="84"/>
    </edge>
    <edge id="85" from="n7" to="J1" priority="2" spreadType="center" shape="8729.91,3342.02 8686.00,3292.74">
        <lane id="85_0" index="0" disallow="pedestrian" speed="13.41" length="66.00" width="3.45" shape="8729.91,3342.02 8686.00,3292.74"/>
        <param key="womd_lane_id" value="85"/>
    </edge>
    <edge id="86" from="J0" to="n8" priority="2" spreadType="center" shape="8691.15,3288.15 8735.06,3337.43">
        <lane id="86_0" index="0" disallow="pedestrian" speed="13.41" length="66.00" width="3.45" shape="8691.15,3288.15 8735.06,3337.43"/>
        <param key="womd_lane_id" value="86"/>
    </edge>
    <edge id="87" from="J0" to="n9" priority="2" spreadType="center" shape="8693.72,3285.86 8737.63,3335.13">
        <lane id="87_0" index="0" disallow="pedestrian" speed="13.41" length="66.00" width="3.45" shape="8693.72,3285.86 8737.63,3335.13"/>
        <param key="womd_lane_id" value="87"/>
    </edge>

    <junction id="J0" type="priority_stop" x="8688.45" y="3279.57" incLanes="84_0 82_0 79_0 78_0" intLanes=":J0_0_0 :J0_7_0 :J0_2_0 :J0_3_0 :J0_4_0 :J0_5_0 :J0_6_0" shape="8688.44,3279.56 8688.46,3279.56 8688.46,3279.58 8688.44,3279.58" customShape="1">
        <request index="0" response="0000000" foes="0001000" cont="0"/>
        <request index="1" response="0110000" foes="1111000" cont="1"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0000010" foes="0001010" cont="0"/>
    </junction>
    <junction id="J1" type="priority" x="8680.27" y="3286.19" incLanes="85_0" intLanes=":J1_0_0" shape="8680.26,3286.18 8680.28,3286.18 8680.28,3286.20 8680.26,3286.20" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="8635.96" y="3223.23" incLanes="" intLanes="" shape="8635.95,3223.22 8635.97,3223.22 8635.97,3223.24 8635.95,3223.24" customShape="1"/>
    <junction id="n1" type="dead_end" x="8638.59" y="3221.01" incLanes="" intLanes="" shape="8638.58,3221.00 8638.60,3221.00 8638.60,3221.02 8638.58,3221.02" customShape="1"/>
    <junction id="n2" type="dead_end" x="8633.32" y="3225.46" incLanes="80_0" intLanes="" shape="8633.32,3225.45 8633.33,3225.45 8633.33,3225.47 8633.32,3225.47" customShape="1"/>
    <junction id="n3" type="dead_end" x="8630.69" y="3227.68" incLanes="81_0" intLanes="" shape="8630.68,3227.67 8630.70,3227.67 8630.70,3227.69 8630.68,3227.69" customShape="1"/>
    <junction id="n4" type="dead_end" x="8766.17" y="3240.79" incLanes="" intLanes="" shape="8766.16,3240.78 8766.18,3240.78 8766.18,3240.80 8766.16,3240.80" customShape="1"/>
    <junction id="n5" type="dead_end" x="8764.62" y="3237.71" incLanes="83_0" intLanes="" shape="8764.61,3237.70 8764.63,3237.70 8764.63,3237.72 8764.61,3237.72" customShape="1"/>
    <junction id="n6" type="dead_end" x="8732.48" y="3339.72" incLanes="" intLanes="" shape="8732.47,3339.71 8732.49,3339.71 8732.49,3339.73 8732.47,3339.73" customShape="1"/>
    <junction id="n7" type="dead_end" x="8729.91" y="3342.02" incLanes="" intLanes="" shape="8729.90,3342.01 8729.92,3342.01 8729.92,3342.03 8729.90,3342.03" customShape="1"/>
    <junction id="n8" type="dead_end" x="8735.06" y="3337.43" incLanes="86_0" intLanes="" shape="8735.05,3337.42 8735.07,3337.42 8735.07,3337.44 8735.05,3337.44" customShape="1"/>
    <junction id="n9" type="dead_end" x="8737.63" y="3335.13" incLanes="87_0" intLanes="" shape="8737.62,3335.12 8737.64,3335.12 8737.64,3335.14 8737.62,3335.14" customShape="1"/>

    <junction id=":J0_7_0" type="internal" x="8684.95" y="3280.52" incLanes=":J0_1_0 79_0" intLanes=":J0_3_0 :J0_4_0 :J0_5_0 :J0_6_0"/>

    <connection from="78" to="86" fromLane="0" toLane="0" shape="8679.81,3275.19 8684.62,3280.78 8691.15,3288.15" via=":J0_6_0" dir="s" state="s"/>
    <connection from="79" to="83" fromLane="0" toLane="0" shape="8682.44,3272.97 8683.10,3273.69 8683.80,3274.35 8684.58,3274.94 8685.00,3275.18 8685.44,3275.40 8685.89,3275.57 8686.36,3275.69 8686.84,3275.76 8687.33,3275.78 8687.81,3275.76 8688.29,3275.69 8689.23,3275.44 8690.59,3274.91 8691.89,3274.26 8694.87,3272.62 8696.60,3271.72" via=":J0_4_0" dir="r" state="M"/>
    <connection from="79" to="87" fromLane="0" toLane="0" shape="8682.44,3272.97 8687.23,3278.53 8693.72,3285.86" via=":J0_5_0" dir="s" state="M"/>
    <connection from="82" to="87" fromLane="0" toLane="0" shape="8698.14,3274.80 8696.83,3275.47 8695.54,3276.18 8694.29,3276.96 8693.50,3277.54 8692.75,3278.18 8692.41,3278.53 8692.10,3278.90 8691.82,3279.31 8691.59,3279.74 8691.42,3280.20 8691.32,3280.68 8691.29,3281.17 8691.33,3281.66 8691.42,3282.14 8691.57,3282.60 8691.99,3283.49 8692.50,3284.32 8693.09,3285.11 8693.72,3285.86" via=":J0_2_0" dir="r" state="s"/>
    <connection from="82" to="80" fromLane="0" toLane="0" shape="8698.14,3274.80 8695.50,3276.20 8690.33,3279.19 8688.57,3280.11 8687.66,3280.52 8686.73,3280.87 8685.77,3281.15 8684.79,3281.32 8683.80,3281.37 8682.81,3281.27 8681.85,3281.02 8680.94,3280.62 8680.08,3280.12 8679.67,3279.83 8678.90,3279.20 8678.18,3278.52 8677.17,3277.42" via=":J0_3_0" dir="l" state="s"/>
    <connection from="84" to="80" fromLane="0" toLane="0" shape="8688.57,3290.45 8682.02,3283.04 8677.17,3277.42" via=":J0_0_0" dir="s" state="M"/>
    <connection from="84" to="83" fromLane="0" toLane="0" shape="8688.57,3290.45 8687.31,3288.94 8686.73,3288.15 8686.18,3287.34 8685.45,3286.06 8685.05,3285.16 8684.89,3284.70 8684.64,3283.75 8684.57,3283.26 8684.54,3282.77 8684.54,3282.28 8684.59,3281.80 8684.68,3281.31 8684.82,3280.84 8685.00,3280.38 8685.45,3279.52 8685.72,3279.11 8686.34,3278.34 8687.39,3277.31 8688.53,3276.38 8690.15,3275.26 8691.82,3274.25 8693.98,3273.06 8696.60,3271.72" via=":J0_1_0" dir="l" state="m"/>
    <connection from="85" to="81" fromLane="0" toLane="0" shape="8686.00,3292.74 8679.41,3285.29 8674.54,3279.64" via=":J1_0_0" dir="s" state="M"/>

    <connection from=":J0_0" to="80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1" to="83" fromLane="0" toLane="0" via=":J0_7_0" dir="l" state="m"/>
    <connection from=":J0_7" to="83" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_2" to="87" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_3" to="80" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_4" to="83" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_5" to="87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_6" to="86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0" to="81" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
