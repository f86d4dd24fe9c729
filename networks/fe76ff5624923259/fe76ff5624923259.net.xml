<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-5165.42,-2431.97,-5007.39,-2310.45" origBoundary="-5165.43,-2431.98,-5007.38,-2310.44" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="9.06" length="20.61" width="3.47" shape="-5071.83,-2394.98 -5073.71,-2395.52 -5075.15,-2395.85 -5076.60,-2396.08 -5078.07,-2396.18 -5079.05,-2396.14 -5080.02,-2395.98 -5080.96,-2395.69 -5081.41,-2395.49 -5081.83,-2395.25 -5082.24,-2394.97 -5082.62,-2394.65 -5083.28,-2393.94 -5083.84,-2393.13 -5084.31,-2392.27 -5084.86,-2390.90 -5085.27,-2389.49 -5085.60,-2388.05 -5085.93,-2386.12"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="11.18" length="27.17" width="3.47" shape="-5071.83,-2394.98 -5078.89,-2397.22 -5085.46,-2399.39 -5091.53,-2401.48 -5097.57,-2403.66"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="11.18" length="26.99" width="3.47" shape="-5096.36,-2406.92 -5090.25,-2404.71 -5084.11,-2402.60 -5077.46,-2400.41 -5070.79,-2398.30"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="11.67" length="6.94" width="3.47" shape="-5096.36,-2406.92 -5094.52,-2406.18 -5092.72,-2405.35 -5091.42,-2404.63 -5090.17,-2403.82"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="11.67" length="19.33" width="3.47" shape="-5090.17,-2403.82 -5089.01,-2402.89 -5088.30,-2402.20 -5087.97,-2401.83 -5087.35,-2401.05 -5087.08,-2400.64 -5086.59,-2399.78 -5086.19,-2398.87 -5086.02,-2398.41 -5085.74,-2397.45 -5085.47,-2395.99 -5085.33,-2394.51 -5085.30,-2393.02 -5085.37,-2391.04 -5085.60,-2388.57 -5085.93,-2386.12"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="10.57" length="21.37" width="3.47" shape="-5089.37,-2386.61 -5089.10,-2388.58 -5088.90,-2390.56 -5088.82,-2392.05 -5088.83,-2393.54 -5088.96,-2395.02 -5089.14,-2396.00 -5089.42,-2396.96 -5089.79,-2397.87 -5090.28,-2398.74 -5090.87,-2399.54 -5091.55,-2400.26 -5091.92,-2400.60 -5092.70,-2401.21 -5093.52,-2401.76 -5094.83,-2402.48 -5096.18,-2403.11 -5097.57,-2403.66"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="10.33" length="27.16" width="3.47" shape="-5089.37,-2386.61 -5088.96,-2389.05 -5088.52,-2390.98 -5087.97,-2392.87 -5087.44,-2394.26 -5086.78,-2395.58 -5086.26,-2396.42 -5085.97,-2396.82 -5085.32,-2397.56 -5084.96,-2397.90 -5084.18,-2398.51 -5083.33,-2399.01 -5082.88,-2399.21 -5081.94,-2399.53 -5081.46,-2399.64 -5080.49,-2399.80 -5079.01,-2399.87 -5077.53,-2399.79 -5076.55,-2399.67 -5075.58,-2399.52 -5074.61,-2399.32 -5073.17,-2398.98 -5070.79,-2398.30"/>
    </edge>

    <edge id="257" from="n0" to="J0" priority="2" spreadType="center" shape="-5164.22,-2431.97 -5096.36,-2406.92">
        <lane id="257_0" index="0" disallow="pedestrian" speed="11.18" length="72.34" width="3.47" shape="-5164.22,-2431.97 -5096.36,-2406.92"/>
        <param key="womd_lane_id" value="257"/>
    </edge>
    <edge id="258" from="J0" to="n1" priority="2" spreadType="center" shape="-5097.57,-2403.66 -5165.42,-2428.71">
        <lane id="258_0" index="0" disallow="pedestrian" speed="11.18" length="72.33" width="3.47" shape="-5097.57,-2403.66 -5165.42,-2428.71"/>
        <param key="womd_lane_id" value="258"/>
    </edge>
    <edge id="259" from="n2" to="J0" priority="2" spreadType="center" shape="-5008.42,-2375.26 -5071.83,-2394.98">
        <lane id="259_0" index="0" disallow="pedestrian" speed="11.18" length="66.41" width="3.47" shape="-5008.42,-2375.26 -5071.83,-2394.98"/>
        <param key="womd_lane_id" value="259"/>
    </edge>
    <edge id="260" from="J0" to="n3" priority="2" spreadType="center" shape="-5070.79,-2398.30 -5007.39,-2378.57">
        <lane id="260_0" index="0" disallow="pedestrian" speed="11.18" length="66.40" width="3.47" shape="-5070.79,-2398.30 -5007.39,-2378.57"/>
        <param key="womd_lane_id" value="260"/>
    </edge>
    <edge id="261" from="n4" to="J0" priority="1" spreadType="center" shape="-5100.36,-2310.95 -5089.37,-2386.61">
        <lane id="261_0" index="0" disallow="pedestrian" speed="13.41" length="76.45" width="3.47" shape="-5100.36,-2310.95 -5089.37,-2386.61"/>
        <param key="womd_lane_id" value="261"/>
    </edge>
    <edge id="262" from="J0" to="n5" priority="2" spreadType="center" shape="-5085.93,-2386.12 -5096.93,-2310.45">
        <lane id="262_0" index="0" disallow="pedestrian" speed="13.41" length="76.47" width="3.47" shape="-5085.93,-2386.12 -5096.93,-2310.45"/>
        <param key="womd_lane_id" value="262"/>
    </edge>

    <junction id="J0" type="priority_stop" x="-5085.31" y="-2396.10" incLanes="259_0 257_0 261_0" intLanes=":J0_0_0 :J0_1_0 :J0_2_0 :J0_6_0 :J0_4_0 :J0_5_0" shape="-5085.32,-2396.11 -5085.30,-2396.11 -5085.30,-2396.09 -5085.32,-2396.09" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="-5164.22" y="-2431.97" incLanes="" intLanes="" shape="-5164.23,-2431.98 -5164.21,-2431.98 -5164.21,-2431.96 -5164.23,-2431.96" customShape="1"/>
    <junction id="n1" type="dead_end" x="-5165.42" y="-2428.71" incLanes="258_0" intLanes="" shape="-5165.43,-2428.72 -5165.41,-2428.72 -5165.41,-2428.70 -5165.43,-2428.70" customShape="1"/>
    <junction id="n2" type="dead_end" x="-5008.42" y="-2375.26" incLanes="" intLanes="" shape="-5008.43,-2375.27 -5008.41,-2375.27 -5008.41,-2375.25 -5008.43,-2375.25" customShape="1"/>
    <junction id="n3" type="dead_end" x="-5007.39" y="-2378.57" incLanes="260_0" intLanes="" shape="-5007.40,-2378.58 -5007.38,-2378.58 -5007.38,-2378.56 -5007.40,-2378.56" customShape="1"/>
    <junction id="n4" type="dead_end" x="-5100.36" y="-2310.95" incLanes="" intLanes="" shape="-5100.38,-2310.96 -5100.35,-2310.96 -5100.35,-2310.94 -5100.38,-2310.94" customShape="1"/>
    <junction id="n5" type="dead_end" x="-5096.93" y="-2310.45" incLanes="262_0" intLanes="" shape="-5096.94,-2310.46 -5096.92,-2310.46 -5096.92,-2310.44 -5096.94,-2310.44" customShape="1"/>

    <junction id=":J0_6_0" type="internal" x="-5090.17" y="-2403.82" incLanes=":J0_3_0 259_0" intLanes=":J0_0_0 :J0_1_0 :J0_5_0"/>

    <connection from="257" to="260" fromLane="0" toLane="0" shape="-5096.36,-2406.92 -5090.25,-2404.71 -5084.11,-2402.60 -5077.46,-2400.41 -5070.79,-2398.30" via=":J0_2_0" dir="s" state="M"/>
    <connection from="257" to="262" fromLane="0" toLane="0" shape="-5096.36,-2406.92 -5094.52,-2406.18 -5092.72,-2405.35 -5091.42,-2404.63 -5090.17,-2403.82 -5089.01,-2402.89 -5088.30,-2402.20 -5087.97,-2401.83 -5087.35,-2401.05 -5087.08,-2400.64 -5086.59,-2399.78 -5086.19,-2398.87 -5086.02,-2398.41 -5085.74,-2397.45 -5085.47,-2395.99 -5085.33,-2394.51 -5085.30,-2393.02 -5085.37,-2391.04 -5085.60,-2388.57 -5085.93,-2386.12" via=":J0_3_0" dir="l" state="m"/>
    <connection from="259" to="262" fromLane="0" toLane="0" shape="-5071.83,-2394.98 -5073.71,-2395.52 -5075.15,-2395.85 -5076.60,-2396.08 -5078.07,-2396.18 -5079.05,-2396.14 -5080.02,-2395.98 -5080.96,-2395.69 -5081.41,-2395.49 -5081.83,-2395.25 -5082.24,-2394.97 -5082.62,-2394.65 -5083.28,-2393.94 -5083.84,-2393.13 -5084.31,-2392.27 -5084.86,-2390.90 -5085.27,-2389.49 -5085.60,-2388.05 -5085.93,-2386.12" via=":J0_0_0" dir="r" state="M"/>
    <connection from="259" to="258" fromLane="0" toLane="0" shape="-5071.83,-2394.98 -5078.89,-2397.22 -5085.46,-2399.39 -5091.53,-2401.48 -5097.57,-2403.66" via=":J0_1_0" dir="s" state="M"/>
    <connection from="261" to="258" fromLane="0" toLane="0" shape="-5089.37,-2386.61 -5089.10,-2388.58 -5088.90,-2390.56 -5088.82,-2392.05 -5088.83,-2393.54 -5088.96,-2395.02 -5089.14,-2396.00 -5089.42,-2396.96 -5089.79,-2397.87 -5090.28,-2398.74 -5090.87,-2399.54 -5091.55,-2400.26 -5091.92,-2400.60 -5092.70,-2401.21 -5093.52,-2401.76 -5094.83,-2402.48 -5096.18,-2403.11 -5097.57,-2403.66" via=":J0_4_0" dir="r" state="s"/>
    <connection from="261" to="260" fromLane="0" toLane="0" shape="-5089.37,-2386.61 -5088.96,-2389.05 -5088.52,-2390.98 -5087.97,-2392.87 -5087.44,-2394.26 -5086.78,-2395.58 -5086.26,-2396.42 -5085.97,-2396.82 -5085.32,-2397.56 -5084.96,-2397.90 -5084.18,-2398.51 -5083.33,-2399.01 -5082.88,-2399.21 -5081.94,-2399.53 -5081.46,-2399.64 -5080.49,-2399.80 -5079.01,-2399.87 -5077.53,-2399.79 -5076.55,-2399.67 -5075.58,-2399.52 -5074.61,-2399.32 -5073.17,-2398.98 -5070.79,-2398.30" via=":J0_5_0" dir="l" state="s"/>

    <connection from=":J0_0" to="262" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_1" to="258" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2" to="260" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3" to="262" fromLane="0" toLane="0" via=":J0_6_0" dir="l" state="m"/>
    <connection from=":J0_6" to="262" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_4" to="258" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_5" to="260" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
