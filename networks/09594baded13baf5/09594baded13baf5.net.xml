<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-8829.88,-5233.99,-8663.14,-5135.80" origBoundary="-8829.89,-5234.04,-8663.13,-5135.79" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="9.59" length="17.80" width="3.59" shape="-8746.11,-5210.87 -8746.97,-5215.24 -8747.30,-5216.68 -8747.56,-5217.64 -8747.87,-5218.58 -8748.25,-5219.49 -8748.73,-5220.35 -8749.02,-5220.76 -8749.33,-5221.14 -8749.68,-5221.48 -8750.06,-5221.80 -8750.47,-5222.08 -8750.90,-5222.33 -8751.81,-5222.70 -8752.77,-5222.96 -8753.74,-5223.11 -8754.73,-5223.18 -8755.72,-5223.20"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="10.13" length="26.93" width="3.59" shape="-8746.11,-5210.87 -8746.88,-5214.79 -8747.31,-5217.24 -8747.59,-5219.22 -8747.77,-5221.20 -8747.80,-5222.70 -8747.68,-5224.19 -8747.49,-5225.17 -8747.36,-5225.65 -8746.98,-5226.58 -8746.75,-5227.01 -8746.47,-5227.43 -8746.16,-5227.82 -8745.81,-5228.18 -8745.43,-5228.50 -8745.03,-5228.80 -8744.60,-5229.06 -8743.70,-5229.48 -8743.24,-5229.66 -8742.28,-5229.93 -8740.81,-5230.20 -8739.32,-5230.35 -8737.32,-5230.39"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="7.94" length="16.02" width="3.59" shape="-8737.39,-5223.21 -8738.36,-5223.19 -8739.33,-5223.11 -8740.28,-5222.94 -8741.21,-5222.65 -8741.65,-5222.44 -8742.06,-5222.19 -8742.44,-5221.88 -8742.76,-5221.52 -8743.03,-5221.12 -8743.24,-5220.68 -8743.39,-5220.22 -8743.50,-5219.74 -8743.56,-5219.26 -8743.60,-5218.29 -8743.55,-5217.32 -8743.45,-5216.36 -8743.23,-5214.92 -8742.59,-5211.58"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="13.41" length="18.33" width="3.59" shape="-8737.39,-5223.21 -8747.30,-5223.25 -8755.72,-5223.20"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="13.41" length="18.41" width="3.59" shape="-8737.36,-5226.80 -8747.31,-5226.85 -8755.77,-5226.79"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="13.41" length="18.50" width="3.59" shape="-8755.82,-5230.38 -8747.32,-5230.44 -8737.32,-5230.39"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="11.54" length="5.73" width="3.59" shape="-8755.82,-5230.38 -8754.83,-5230.38 -8753.84,-5230.33 -8752.37,-5230.16 -8750.92,-5229.84 -8750.18,-5229.59"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian" speed="11.54" length="20.50" width="3.59" shape="-8750.18,-5229.59 -8749.98,-5229.52 -8749.08,-5229.10 -8748.66,-5228.85 -8747.86,-5228.27 -8747.14,-5227.59 -8746.52,-5226.81 -8746.00,-5225.98 -8745.77,-5225.54 -8745.36,-5224.63 -8745.03,-5223.70 -8744.61,-5222.28 -8744.27,-5220.83 -8743.98,-5219.38 -8743.05,-5214.01 -8742.59,-5211.58"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" disallow="pedestrian" speed="13.41" length="18.58" width="3.59" shape="-8755.87,-5233.98 -8747.07,-5234.04 -8737.29,-5233.99"/>
    </edge>

    <edge id="288" from="n0" to="J0" priority="2" spreadType="center" shape="-8663.20,-5226.10 -8737.36,-5226.80">
        <lane id="288_0" index="0" disallow="pedestrian" speed="13.41" length="74.16" width="3.59" shape="-8663.20,-5226.10 -8737.36,-5226.80"/>
        <param key="womd_lane_id" value="288"/>
    </edge>
    <edge id="289" from="n1" to="J0" priority="2" spreadType="center" shape="-8663.24,-5222.50 -8737.39,-5223.21">
        <lane id="289_0" index="0" disallow="pedestrian" speed="13.41" length="74.15" width="3.59" shape="-8663.24,-5222.50 -8737.39,-5223.21"/>
        <param key="womd_lane_id" value="289"/>
    </edge>
    <edge id="290" from="J0" to="n2" priority="2" spreadType="center" shape="-8737.32,-5230.39 -8663.17,-5229.69">
        <lane id="290_0" index="0" disallow="pedestrian" speed="13.41" length="74.15" width="3.59" shape="-8737.32,-5230.39 -8663.17,-5229.69"/>
        <param key="womd_lane_id" value="290"/>
    </edge>
    <edge id="291" from="J1" to="n3" priority="2" spreadType="center" shape="-8737.29,-5233.99 -8663.14,-5233.28">
        <lane id="291_0" index="0" disallow="pedestrian" speed="13.41" length="74.15" width="3.59" shape="-8737.29,-5233.99 -8663.14,-5233.28"/>
        <param key="womd_lane_id" value="291"/>
    </edge>
    <edge id="292" from="n4" to="J0" priority="1" spreadType="center" shape="-8731.01,-5135.80 -8746.11,-5210.87">
        <lane id="292_0" index="0" disallow="pedestrian" speed="11.18" length="76.57" width="3.59" shape="-8731.01,-5135.80 -8746.11,-5210.87"/>
        <param key="womd_lane_id" value="292"/>
    </edge>
    <edge id="293" from="J0" to="n5" priority="2" spreadType="center" shape="-8742.59,-5211.58 -8727.49,-5136.51">
        <lane id="293_0" index="0" disallow="pedestrian" speed="11.18" length="76.57" width="3.59" shape="-8742.59,-5211.58 -8727.49,-5136.51"/>
        <param key="womd_lane_id" value="293"/>
    </edge>
    <edge id="294" from="n6" to="J0" priority="2" spreadType="center" shape="-8829.83,-5229.35 -8755.82,-5230.38">
        <lane id="294_0" index="0" disallow="pedestrian" speed="13.41" length="74.02" width="3.59" shape="-8829.83,-5229.35 -8755.82,-5230.38"/>
        <param key="womd_lane_id" value="294"/>
    </edge>
    <edge id="295" from="n7" to="J1" priority="2" spreadType="center" shape="-8829.88,-5232.94 -8755.87,-5233.98">
        <lane id="295_0" index="0" disallow="pedestrian" speed="13.41" length="74.02" width="3.59" shape="-8829.88,-5232.94 -8755.87,-5233.98"/>
        <param key="womd_lane_id" value="295"/>
    </edge>
    <edge id="296" from="J0" to="n8" priority="2" spreadType="center" shape="-8755.77,-5226.79 -8829.78,-5225.76">
        <lane id="296_0" index="0" disallow="pedestrian" speed="13.41" length="74.02" width="3.59" shape="-8755.77,-5226.79 -8829.78,-5225.76"/>
        <param key="womd_lane_id" value="296"/>
    </edge>
    <edge id="297" from="J0" to="n9" priority="2" spreadType="center" shape="-8755.72,-5223.20 -8829.73,-5222.16">
        <lane id="297_0" index="0" disallow="pedestrian" speed="13.41" length="74.02" width="3.59" shape="-8755.72,-5223.20 -8829.73,-5222.16"/>
        <param key="womd_lane_id" value="297"/>
    </edge>

    <junction id="J0" type="priority_stop" x="-8746.01" y="-5222.90" incLanes="292_0 289_0 288_0 294_0" intLanes=":J0_0_0 :J0_1_0 :J0_2_0 :J0_3_0 :J0_4_0 :J0_5_0 :J0_7_0" shape="-8746.02,-5222.91 -8746.00,-5222.91 -8746.00,-5222.89 -8746.02,-5222.89" customShape="1">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="1000010" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0010000" foes="0011110" cont="1"/>
    </junction>
    <junction id="J1" type="priority" x="-8746.58" y="-5233.98" incLanes="295_0" intLanes=":J1_0_0" shape="-8746.59,-5233.99 -8746.57,-5233.99 -8746.57,-5233.97 -8746.59,-5233.97" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n0" type="dead_end" x="-8663.20" y="-5226.10" incLanes="" intLanes="" shape="-8663.22,-5226.11 -8663.20,-5226.11 -8663.20,-5226.09 -8663.22,-5226.09" customShape="1"/>
    <junction id="n1" type="dead_end" x="-8663.24" y="-5222.50" incLanes="" intLanes="" shape="-8663.25,-5222.51 -8663.23,-5222.51 -8663.23,-5222.49 -8663.25,-5222.49" customShape="1"/>
    <junction id="n2" type="dead_end" x="-8663.17" y="-5229.69" incLanes="290_0" intLanes="" shape="-8663.18,-5229.70 -8663.16,-5229.70 -8663.16,-5229.68 -8663.18,-5229.68" customShape="1"/>
    <junction id="n3" type="dead_end" x="-8663.14" y="-5233.28" incLanes="291_0" intLanes="" shape="-8663.15,-5233.30 -8663.13,-5233.30 -8663.13,-5233.27 -8663.15,-5233.27" customShape="1"/>
    <junction id="n4" type="dead_end" x="-8731.01" y="-5135.80" incLanes="" intLanes="" shape="-8731.02,-5135.81 -8731.00,-5135.81 -8731.00,-5135.79 -8731.02,-5135.79" customShape="1"/>
    <junction id="n5" type="dead_end" x="-8727.49" y="-5136.51" incLanes="293_0" intLanes="" shape="-8727.50,-5136.52 -8727.48,-5136.52 -8727.48,-5136.50 -8727.50,-5136.50" customShape="1"/>
    <junction id="n6" type="dead_end" x="-8829.83" y="-5229.35" incLanes="" intLanes="" shape="-8829.84,-5229.36 -8829.82,-5229.36 -8829.82,-5229.34 -8829.84,-5229.34" customShape="1"/>
    <junction id="n7" type="dead_end" x="-8829.88" y="-5232.94" incLanes="" intLanes="" shape="-8829.89,-5232.95 -8829.87,-5232.95 -8829.87,-5232.93 -8829.89,-5232.93" customShape="1"/>
    <junction id="n8" type="dead_end" x="-8829.78" y="-5225.76" incLanes="296_0" intLanes="" shape="-8829.79,-5225.76 -8829.77,-5225.76 -8829.77,-5225.74 -8829.79,-5225.74" customShape="1"/>
    <junction id="n9" type="dead_end" x="-8829.73" y="-5222.16" incLanes="297_0" intLanes="" shape="-8829.74,-5222.17 -8829.72,-5222.17 -8829.72,-5222.15 -8829.74,-5222.15" customShape="1"/>

    <junction id=":J0_7_0" type="internal" x="-8750.18" y="-5229.59" incLanes=":J0_6_0 288_0" intLanes=":J0_1_0 :J0_2_0 :J0_3_0 :J0_4_0"/>

    <connection from="288" to="296" fromLane="0" toLane="0" shape="-8737.36,-5226.80 -8747.31,-5226.85 -8755.77,-5226.79" via=":J0_4_0" dir="s" state="M"/>
    <connection from="289" to="293" fromLane="0" toLane="0" shape="-8737.39,-5223.21 -8738.36,-5223.19 -8739.33,-5223.11 -8740.28,-5222.94 -8741.21,-5222.65 -8741.65,-5222.44 -8742.06,-5222.19 -8742.44,-5221.88 -8742.76,-5221.52 -8743.03,-5221.12 -8743.24,-5220.68 -8743.39,-5220.22 -8743.50,-5219.74 -8743.56,-5219.26 -8743.60,-5218.29 -8743.55,-5217.32 -8743.45,-5216.36 -8743.23,-5214.92 -8742.59,-5211.58" via=":J0_2_0" dir="r" state="s"/>
    <connection from="289" to="297" fromLane="0" toLane="0" shape="-8737.39,-5223.21 -8747.30,-5223.25 -8755.72,-5223.20" via=":J0_3_0" dir="s" state="s"/>
    <connection from="292" to="297" fromLane="0" toLane="0" shape="-8746.11,-5210.87 -8746.97,-5215.24 -8747.30,-5216.68 -8747.56,-5217.64 -8747.87,-5218.58 -8748.25,-5219.49 -8748.73,-5220.35 -8749.02,-5220.76 -8749.33,-5221.14 -8749.68,-5221.48 -8750.06,-5221.80 -8750.47,-5222.08 -8750.90,-5222.33 -8751.81,-5222.70 -8752.77,-5222.96 -8753.74,-5223.11 -8754.73,-5223.18 -8755.72,-5223.20" via=":J0_0_0" dir="r" state="s"/>
    <connection from="292" to="290" fromLane="0" toLane="0" shape="-8746.11,-5210.87 -8746.88,-5214.79 -8747.31,-5217.24 -8747.59,-5219.22 -8747.77,-5221.20 -8747.80,-5222.70 -8747.68,-5224.19 -8747.49,-5225.17 -8747.36,-5225.65 -8746.98,-5226.58 -8746.75,-5227.01 -8746.47,-5227.43 -8746.16,-5227.82 -8745.81,-5228.18 -8745.43,-5228.50 -8745.03,-5228.80 -8744.60,-5229.06 -8743.70,-5229.48 -8743.24,-5229.66 -8742.28,-5229.93 -8740.81,-5230.20 -8739.32,-5230.35 -8737.32,-5230.39" via=":J0_1_0" dir="l" state="s"/>
    <connection from="294" to="290" fromLane="0" toLane="0" shape="-8755.82,-5230.38 -8747.32,-5230.44 -8737.32,-5230.39" via=":J0_5_0" dir="s" state="M"/>
    <connection from="294" to="293" fromLane="0" toLane="0" shape="-8755.82,-5230.38 -8754.83,-5230.38 -8753.84,-5230.33 -8752.37,-5230.16 -8750.92,-5229.84 -8749.98,-5229.52 -8749.08,-5229.10 -8748.66,-5228.85 -8747.86,-5228.27 -8747.14,-5227.59 -8746.52,-5226.81 -8746.00,-5225.98 -8745.77,-5225.54 -8745.36,-5224.63 -8745.03,-5223.70 -8744.61,-5222.28 -8744.27,-5220.83 -8743.98,-5219.38 -8743.05,-5214.01 -8742.59,-5211.58" via=":J0_6_0" dir="L" state="m"/>
    <connection from="295" to="291" fromLane="0" toLane="0" shape="-8755.87,-5233.98 -8747.07,-5234.04 -8737.29,-5233.99" via=":J1_0_0" dir="s" state="M"/>

    <connection from=":J0_0" to="297" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_1" to="290" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_2" to="293" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_3" to="297" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4" to="296" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5" to="290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_6" to="293" fromLane="0" toLane="0" via=":J0_7_0" dir="L" state="m"/>
    <connection from=":J0_7" to="293" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":J1_0" to="291" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
