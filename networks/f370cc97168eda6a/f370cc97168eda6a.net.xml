<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="5181.99,-6742.90,5358.21,-6591.98" origBoundary="5181.98,-6742.91,5358.22,-6591.97" projParameter="!"/>

    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" disallow="pedestrian" speed="10.16" length="21.68" width="3.67" shape="5298.22,-6657.44 5296.27,-6657.74 5294.80,-6657.91 5293.32,-6657.99 5291.85,-6657.97 5290.38,-6657.80 5289.42,-6657.58 5288.49,-6657.25 5287.61,-6656.81 5286.80,-6656.25 5286.06,-6655.60 5285.41,-6654.86 5285.11,-6654.46 5284.58,-6653.64 5283.89,-6652.33 5283.31,-6650.97 5282.82,-6649.57 5282.25,-6647.69"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" disallow="pedestrian" speed="11.18" length="43.60" width="3.67" shape="5298.22,-6657.44 5292.86,-6658.41 5287.50,-6659.45 5282.17,-6660.56 5276.85,-6661.74 5271.54,-6662.99 5266.26,-6664.31 5260.98,-6665.70 5255.73,-6667.15"/>
    </edge>
    <edge id=":J0_2" function="internal">
        <lane id=":J0_2_0" index="0" disallow="pedestrian" speed="11.18" length="14.24" width="3.67" shape="5298.22,-6657.44 5294.31,-6658.16 5291.39,-6658.78 5288.98,-6659.38 5287.56,-6659.81 5286.61,-6660.12 5285.68,-6660.47 5284.77,-6660.86 5284.47,-6661.00"/>
    </edge>
    <edge id=":J0_16" function="internal">
        <lane id=":J0_16_0" index="0" disallow="pedestrian" speed="11.18" length="19.54" width="3.67" shape="5284.47,-6661.00 5283.87,-6661.29 5283.01,-6661.77 5282.18,-6662.32 5281.78,-6662.62 5281.03,-6663.28 5280.69,-6663.63 5280.06,-6664.40 5279.78,-6664.81 5279.54,-6665.24 5279.12,-6666.14 5278.95,-6666.61 5278.70,-6667.58 5278.62,-6668.06 5278.52,-6669.05 5278.50,-6670.04 5278.55,-6671.04 5278.65,-6672.02 5278.81,-6673.01 5279.01,-6673.98 5279.38,-6675.42 5280.12,-6677.80"/>
    </edge>
    <edge id=":J0_3" function="internal">
        <lane id=":J0_3_0" index="0" disallow="pedestrian" speed="8.79" length="19.29" width="3.67" shape="5290.51,-6674.21 5290.06,-6672.80 5289.68,-6671.37 5289.41,-6669.91 5289.31,-6668.92 5289.30,-6667.93 5289.42,-6666.95 5289.53,-6666.47 5289.68,-6666.00 5289.88,-6665.55 5290.12,-6665.11 5290.40,-6664.71 5290.72,-6664.33 5291.07,-6663.98 5291.45,-6663.66 5292.27,-6663.10 5293.14,-6662.65 5294.06,-6662.27 5295.47,-6661.80 5296.91,-6661.44 5298.85,-6661.05"/>
    </edge>
    <edge id=":J0_4" function="internal">
        <lane id=":J0_4_0" index="0" disallow="pedestrian" speed="11.18" length="27.78" width="3.67" shape="5290.51,-6674.21 5288.14,-6667.16 5286.02,-6660.54 5284.02,-6653.89 5282.25,-6647.69"/>
    </edge>
    <edge id=":J0_5" function="internal">
        <lane id=":J0_5_0" index="0" disallow="pedestrian" speed="11.18" length="28.02" width="3.67" shape="5287.05,-6675.41 5284.70,-6668.42 5282.60,-6661.86 5280.60,-6655.28 5278.72,-6648.66"/>
    </edge>
    <edge id=":J0_6" function="internal">
        <lane id=":J0_6_0" index="0" disallow="pedestrian" speed="11.18" length="28.25" width="3.67" shape="5283.58,-6676.60 5281.21,-6669.55 5279.10,-6662.94 5277.08,-6656.30 5275.18,-6649.63"/>
    </edge>
    <edge id=":J0_7" function="internal">
        <lane id=":J0_7_0" index="0" disallow="pedestrian" speed="11.18" length="7.73" width="3.67" shape="5283.58,-6676.60 5282.70,-6674.26 5282.10,-6672.89 5281.67,-6671.99 5281.20,-6671.11 5280.69,-6670.25 5280.28,-6669.64"/>
    </edge>
    <edge id=":J0_17" function="internal">
        <lane id=":J0_17_0" index="0" disallow="pedestrian" speed="11.18" length="26.75" width="3.67" shape="5280.28,-6669.64 5280.14,-6669.42 5279.54,-6668.62 5278.89,-6667.86 5278.18,-6667.15 5277.42,-6666.51 5277.01,-6666.21 5276.16,-6665.69 5275.72,-6665.45 5275.27,-6665.24 5274.33,-6664.89 5273.86,-6664.75 5272.88,-6664.52 5271.40,-6664.33 5270.40,-6664.29 5269.40,-6664.30 5267.41,-6664.46 5266.42,-6664.59 5264.94,-6664.84 5262.49,-6665.36 5259.59,-6666.09 5255.73,-6667.15"/>
    </edge>
    <edge id=":J0_8" function="internal">
        <lane id=":J0_8_0" index="0" disallow="pedestrian" speed="10.12" length="22.23" width="3.67" shape="5256.74,-6670.68 5258.65,-6670.18 5260.11,-6669.89 5261.58,-6669.69 5263.06,-6669.62 5264.04,-6669.67 5264.53,-6669.73 5265.50,-6669.94 5266.43,-6670.26 5267.32,-6670.70 5268.13,-6671.27 5268.86,-6671.93 5269.52,-6672.67 5270.38,-6673.87 5271.11,-6675.16 5271.76,-6676.50 5272.51,-6678.32 5273.18,-6680.18"/>
    </edge>
    <edge id=":J0_9" function="internal">
        <lane id=":J0_9_0" index="0" disallow="pedestrian" speed="11.18" length="43.22" width="3.67" shape="5256.74,-6670.68 5261.52,-6669.35 5266.81,-6667.95 5272.11,-6666.62 5277.42,-6665.37 5282.76,-6664.18 5288.11,-6663.07 5293.47,-6662.03 5298.85,-6661.05"/>
    </edge>
    <edge id=":J0_10" function="internal">
        <lane id=":J0_10_0" index="0" disallow="pedestrian" speed="11.18" length="13.74" width="3.67" shape="5256.74,-6670.68 5261.03,-6669.44 5263.87,-6668.57 5266.21,-6667.77 5268.06,-6667.04 5269.73,-6666.27"/>
    </edge>
    <edge id=":J0_18" function="internal">
        <lane id=":J0_18_0" index="0" disallow="pedestrian" speed="11.18" length="19.46" width="3.67" shape="5269.73,-6666.27 5269.86,-6666.21 5270.73,-6665.74 5271.57,-6665.22 5272.77,-6664.33 5273.50,-6663.66 5273.84,-6663.31 5274.47,-6662.54 5274.75,-6662.13 5275.00,-6661.71 5275.44,-6660.82 5275.62,-6660.36 5275.91,-6659.41 5276.02,-6658.92 5276.17,-6657.95 5276.25,-6656.96 5276.25,-6655.97 5276.20,-6654.98 5276.09,-6653.99 5275.76,-6652.04 5275.55,-6651.07 5275.18,-6649.63"/>
    </edge>
    <edge id=":J0_11" function="internal">
        <lane id=":J0_11_0" index="0" disallow="pedestrian" speed="9.52" length="20.22" width="3.67" shape="5264.58,-6652.54 5265.05,-6654.46 5265.32,-6655.91 5265.48,-6657.38 5265.51,-6658.37 5265.45,-6659.35 5265.28,-6660.32 5264.98,-6661.26 5264.54,-6662.14 5263.96,-6662.95 5263.28,-6663.66 5262.51,-6664.28 5261.69,-6664.82 5260.38,-6665.50 5259.01,-6666.08 5257.62,-6666.58 5255.73,-6667.15"/>
    </edge>
    <edge id=":J0_12" function="internal">
        <lane id=":J0_12_0" index="0" disallow="pedestrian" speed="11.18" length="28.95" width="3.67" shape="5264.58,-6652.54 5266.49,-6659.26 5268.52,-6665.95 5270.80,-6673.08 5273.18,-6680.18"/>
    </edge>
    <edge id=":J0_13" function="internal">
        <lane id=":J0_13_0" index="0" disallow="pedestrian" speed="11.18" length="28.72" width="3.67" shape="5268.12,-6651.57 5270.01,-6658.24 5272.02,-6664.87 5274.28,-6671.95 5276.65,-6678.99"/>
    </edge>
    <edge id=":J0_14" function="internal">
        <lane id=":J0_14_0" index="0" disallow="pedestrian" speed="11.18" length="28.49" width="3.67" shape="5271.65,-6650.60 5273.56,-6657.33 5275.59,-6664.02 5277.73,-6670.69 5280.12,-6677.80"/>
    </edge>
    <edge id=":J0_15" function="internal">
        <lane id=":J0_15_0" index="0" disallow="pedestrian" speed="11.18" length="7.65" width="3.67" shape="5271.65,-6650.60 5272.07,-6652.03 5272.38,-6652.98 5273.10,-6654.83 5273.52,-6655.74 5273.97,-6656.62 5274.48,-6657.48 5274.58,-6657.63"/>
    </edge>
    <edge id=":J0_19" function="internal">
        <lane id=":J0_19_0" index="0" disallow="pedestrian" speed="11.18" length="26.19" width="3.67" shape="5274.58,-6657.63 5275.04,-6658.30 5275.66,-6659.08 5275.99,-6659.45 5276.71,-6660.14 5277.09,-6660.46 5277.90,-6661.04 5278.32,-6661.30 5278.76,-6661.54 5279.67,-6661.94 5280.14,-6662.11 5281.09,-6662.39 5282.56,-6662.67 5283.55,-6662.77 5284.54,-6662.82 5286.53,-6662.80 5288.52,-6662.65 5290.99,-6662.35 5293.94,-6661.90 5298.85,-6661.05"/>
    </edge>

    <edge id="216" from="n0" to="J0" priority="2" spreadType="center" shape="5182.99,-6691.72 5256.74,-6670.68">
        <lane id="216_0" index="0" disallow="pedestrian" speed="11.18" length="76.69" width="3.67" shape="5182.99,-6691.72 5256.74,-6670.68"/>
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="217" from="J0" to="n1" priority="2" spreadType="center" shape="5255.73,-6667.15 5181.99,-6688.20">
        <lane id="217_0" index="0" disallow="pedestrian" speed="11.18" length="76.69" width="3.67" shape="5255.73,-6667.15 5181.99,-6688.20"/>
        <param key="womd_lane_id" value="217"/>
    </edge>
    <edge id="218" from="n2" to="J0" priority="2" spreadType="center" shape="5305.19,-6739.32 5283.58,-6676.60">
        <lane id="218_0" index="0" disallow="pedestrian" speed="11.18" length="66.34" width="3.67" shape="5305.19,-6739.32 5283.58,-6676.60"/>
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="219" from="n3" to="J0" priority="2" spreadType="center" shape="5308.65,-6738.13 5287.05,-6675.41">
        <lane id="219_0" index="0" disallow="pedestrian" speed="11.18" length="66.34" width="3.67" shape="5308.65,-6738.13 5287.05,-6675.41"/>
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="220" from="n4" to="J0" priority="2" spreadType="center" shape="5312.12,-6736.94 5290.51,-6674.21">
        <lane id="220_0" index="0" disallow="pedestrian" speed="11.18" length="66.35" width="3.67" shape="5312.12,-6736.94 5290.51,-6674.21"/>
        <param key="womd_lane_id" value="220"/>
    </edge>
    <edge id="221" from="J0" to="n5" priority="2" spreadType="center" shape="5280.12,-6677.80 5301.72,-6740.52">
        <lane id="221_0" index="0" disallow="pedestrian" speed="11.18" length="66.34" width="3.67" shape="5280.12,-6677.80 5301.72,-6740.52"/>
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="222" from="J0" to="n6" priority="2" spreadType="center" shape="5276.65,-6678.99 5298.26,-6741.71">
        <lane id="222_0" index="0" disallow="pedestrian" speed="11.18" length="66.34" width="3.67" shape="5276.65,-6678.99 5298.26,-6741.71"/>
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="223" from="J0" to="n7" priority="2" spreadType="center" shape="5273.18,-6680.18 5294.79,-6742.90">
        <lane id="223_0" index="0" disallow="pedestrian" speed="11.18" length="66.34" width="3.67" shape="5273.18,-6680.18 5294.79,-6742.90"/>
        <param key="womd_lane_id" value="223"/>
    </edge>
    <edge id="224" from="n8" to="J0" priority="2" spreadType="center" shape="5357.58,-6647.12 5298.22,-6657.44">
        <lane id="224_0" index="0" disallow="pedestrian" speed="11.18" length="60.25" width="3.67" shape="5357.58,-6647.12 5298.22,-6657.44"/>
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="225" from="J0" to="n9" priority="2" spreadType="center" shape="5298.85,-6661.05 5358.21,-6650.73">
        <lane id="225_0" index="0" disallow="pedestrian" speed="11.18" length="60.25" width="3.67" shape="5298.85,-6661.05 5358.21,-6650.73"/>
        <param key="womd_lane_id" value="225"/>
    </edge>
    <edge id="226" from="n10" to="J0" priority="2" spreadType="center" shape="5256.35,-6594.89 5271.65,-6650.60">
        <lane id="226_0" index="0" disallow="pedestrian" speed="11.18" length="57.77" width="3.67" shape="5256.35,-6594.89 5271.65,-6650.60"/>
        <param key="womd_lane_id" value="226"/>
    </edge>
    <edge id="227" from="n11" to="J0" priority="2" spreadType="center" shape="5252.81,-6595.86 5268.12,-6651.57">
        <lane id="227_0" index="0" disallow="pedestrian" speed="11.18" length="57.78" width="3.67" shape="5252.81,-6595.86 5268.12,-6651.57"/>
        <param key="womd_lane_id" value="227"/>
    </edge>
    <edge id="228" from="n12" to="J0" priority="2" spreadType="center" shape="5249.28,-6596.83 5264.58,-6652.54">
        <lane id="228_0" index="0" disallow="pedestrian" speed="11.18" length="57.77" width="3.67" shape="5249.28,-6596.83 5264.58,-6652.54"/>
        <param key="womd_lane_id" value="228"/>
    </edge>
    <edge id="229" from="J0" to="n13" priority="2" spreadType="center" shape="5275.18,-6649.63 5259.88,-6593.92">
        <lane id="229_0" index="0" disallow="pedestrian" speed="11.18" length="57.77" width="3.67" shape="5275.18,-6649.63 5259.88,-6593.92"/>
        <param key="womd_lane_id" value="229"/>
    </edge>
    <edge id="230" from="J0" to="n14" priority="2" spreadType="center" shape="5278.72,-6648.66 5263.42,-6592.95">
        <lane id="230_0" index="0" disallow="pedestrian" speed="11.18" length="57.77" width="3.67" shape="5278.72,-6648.66 5263.42,-6592.95"/>
        <param key="womd_lane_id" value="230"/>
    </edge>
    <edge id="231" from="J0" to="n15" priority="2" spreadType="center" shape="5282.25,-6647.69 5266.95,-6591.98">
        <lane id="231_0" index="0" disallow="pedestrian" speed="11.18" length="57.77" width="3.67" shape="5282.25,-6647.69 5266.95,-6591.98"/>
        <param key="womd_lane_id" value="231"/>
    </edge>

    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="0.20"  state="rrrgggggrrrggggg"/>
        <phase duration="3"  state="rrryyyyyrrryyyyy"/>
        <phase duration="1.50"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="4.40"  state="ggGrrrrrggGrrrrr"/>
    </tlLogic>

    <junction id="J0" type="traffic_light" x="5277.57" y="-6663.76" incLanes="224_0 220_0 219_0 218_0 216_0 228_0 227_0 226_0" intLanes=":J0_0_0 :J0_1_0 :J0_16_0 :J0_3_0 :J0_4_0 :J0_5_0 :J0_6_0 :J0_17_0 :J0_8_0 :J0_9_0 :J0_18_0 :J0_11_0 :J0_12_0 :J0_13_0 :J0_14_0 :J0_19_0" shape="5277.56,-6663.77 5277.58,-6663.77 5277.58,-6663.75 5277.56,-6663.75" customShape="1">
        <request index="0"  response="0000000000010000" foes="0000000000010000" cont="0"/>
        <request index="1"  response="1111000010100000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1100001011110000" foes="1100001011110000" cont="1"/>
        <request index="3"  response="0000001000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000000000000110" foes="1000001000000111" cont="0"/>
        <request index="5"  response="0000000000000100" foes="1000001000000110" cont="0"/>
        <request index="6"  response="0000010000000110" foes="1000011000000110" cont="0"/>
        <request index="7"  response="0111111000000110" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0001000000000000" foes="0001000000000000" cont="0"/>
        <request index="9"  response="1010000011110000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011000010" foes="1111000011000010" cont="1"/>
        <request index="11" response="0000000000000010" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000011000000000" foes="0000011110000010" cont="0"/>
        <request index="13" response="0000010000000000" foes="0000011010000010" cont="0"/>
        <request index="14" response="0000011000000100" foes="0000011010000110" cont="0"/>
        <request index="15" response="0000011001111110" foes="0000011001111110" cont="1"/>
    </junction>
    <junction id="n0" type="dead_end" x="5182.99" y="-6691.72" incLanes="" intLanes="" shape="5182.98,-6691.73 5183.00,-6691.73 5183.00,-6691.71 5182.98,-6691.71" customShape="1"/>
    <junction id="n1" type="dead_end" x="5181.99" y="-6688.20" incLanes="217_0" intLanes="" shape="5181.98,-6688.21 5182.00,-6688.21 5182.00,-6688.19 5181.98,-6688.19" customShape="1"/>
    <junction id="n10" type="dead_end" x="5256.35" y="-6594.89" incLanes="" intLanes="" shape="5256.34,-6594.90 5256.36,-6594.90 5256.36,-6594.88 5256.34,-6594.88" customShape="1"/>
    <junction id="n11" type="dead_end" x="5252.81" y="-6595.86" incLanes="" intLanes="" shape="5252.80,-6595.87 5252.82,-6595.87 5252.82,-6595.85 5252.80,-6595.85" customShape="1"/>
    <junction id="n12" type="dead_end" x="5249.28" y="-6596.83" incLanes="" intLanes="" shape="5249.27,-6596.84 5249.29,-6596.84 5249.29,-6596.82 5249.27,-6596.82" customShape="1"/>
    <junction id="n13" type="dead_end" x="5259.88" y="-6593.92" incLanes="229_0" intLanes="" shape="5259.87,-6593.93 5259.89,-6593.93 5259.89,-6593.91 5259.87,-6593.91" customShape="1"/>
    <junction id="n14" type="dead_end" x="5263.42" y="-6592.95" incLanes="230_0" intLanes="" shape="5263.41,-6592.96 5263.43,-6592.96 5263.43,-6592.94 5263.41,-6592.94" customShape="1"/>
    <junction id="n15" type="dead_end" x="5266.95" y="-6591.98" incLanes="231_0" intLanes="" shape="5266.94,-6591.99 5266.96,-6591.99 5266.96,-6591.97 5266.94,-6591.97" customShape="1"/>
    <junction id="n2" type="dead_end" x="5305.19" y="-6739.32" incLanes="" intLanes="" shape="5305.18,-6739.33 5305.20,-6739.33 5305.20,-6739.31 5305.18,-6739.31" customShape="1"/>
    <junction id="n3" type="dead_end" x="5308.65" y="-6738.13" incLanes="" intLanes="" shape="5308.64,-6738.14 5308.66,-6738.14 5308.66,-6738.12 5308.64,-6738.12" customShape="1"/>
    <junction id="n4" type="dead_end" x="5312.12" y="-6736.94" incLanes="" intLanes="" shape="5312.11,-6736.94 5312.13,-6736.94 5312.13,-6736.92 5312.11,-6736.92" customShape="1"/>
    <junction id="n5" type="dead_end" x="5301.72" y="-6740.52" incLanes="221_0" intLanes="" shape="5301.71,-6740.53 5301.73,-6740.53 5301.73,-6740.51 5301.71,-6740.51" customShape="1"/>
    <junction id="n6" type="dead_end" x="5298.26" y="-6741.71" incLanes="222_0" intLanes="" shape="5298.25,-6741.72 5298.27,-6741.72 5298.27,-6741.70 5298.25,-6741.70" customShape="1"/>
    <junction id="n7" type="dead_end" x="5294.79" y="-6742.90" incLanes="223_0" intLanes="" shape="5294.78,-6742.91 5294.80,-6742.91 5294.80,-6742.89 5294.78,-6742.89" customShape="1"/>
    <junction id="n8" type="dead_end" x="5357.58" y="-6647.12" incLanes="" intLanes="" shape="5357.57,-6647.13 5357.59,-6647.13 5357.59,-6647.11 5357.57,-6647.11" customShape="1"/>
    <junction id="n9" type="dead_end" x="5358.21" y="-6650.73" incLanes="225_0" intLanes="" shape="5358.20,-6650.74 5358.22,-6650.74 5358.22,-6650.72 5358.20,-6650.72" customShape="1"/>

    <junction id=":J0_16_0" type="internal" x="5284.47" y="-6661.00" incLanes=":J0_2_0 216_0" intLanes=":J0_4_0 :J0_5_0 :J0_6_0 :J0_7_0 :J0_9_0 :J0_14_0 :J0_15_0"/>
    <junction id=":J0_17_0" type="internal" x="5280.28" y="-6669.64" incLanes=":J0_7_0 226_0 227_0 228_0" intLanes=":J0_1_0 :J0_2_0 :J0_9_0 :J0_10_0 :J0_11_0 :J0_12_0 :J0_13_0 :J0_14_0"/>
    <junction id=":J0_18_0" type="internal" x="5269.73" y="-6666.27" incLanes=":J0_10_0 224_0" intLanes=":J0_1_0 :J0_6_0 :J0_7_0 :J0_12_0 :J0_13_0 :J0_14_0 :J0_15_0"/>
    <junction id=":J0_19_0" type="internal" x="5274.58" y="-6657.63" incLanes=":J0_15_0 218_0 219_0 220_0" intLanes=":J0_1_0 :J0_2_0 :J0_3_0 :J0_4_0 :J0_5_0 :J0_6_0 :J0_9_0 :J0_10_0"/>

    <connection from="216" to="223" fromLane="0" toLane="0" shape="5256.74,-6670.68 5258.65,-6670.18 5260.11,-6669.89 5261.58,-6669.69 5263.06,-6669.62 5264.04,-6669.67 5264.53,-6669.73 5265.50,-6669.94 5266.43,-6670.26 5267.32,-6670.70 5268.13,-6671.27 5268.86,-6671.93 5269.52,-6672.67 5270.38,-6673.87 5271.11,-6675.16 5271.76,-6676.50 5272.51,-6678.32 5273.18,-6680.18" via=":J0_8_0" tl="J0" linkIndex="2" dir="r" state="o"/>
    <connection from="216" to="225" fromLane="0" toLane="0" shape="5256.74,-6670.68 5261.52,-6669.35 5266.81,-6667.95 5272.11,-6666.62 5277.42,-6665.37 5282.76,-6664.18 5288.11,-6663.07 5293.47,-6662.03 5298.85,-6661.05" via=":J0_9_0" tl="J0" linkIndex="1" dir="s" state="o"/>
    <connection from="216" to="229" fromLane="0" toLane="0" shape="5256.74,-6670.68 5261.03,-6669.44 5263.87,-6668.57 5266.21,-6667.77 5268.06,-6667.04 5269.86,-6666.21 5270.73,-6665.74 5271.57,-6665.22 5272.77,-6664.33 5273.50,-6663.66 5273.84,-6663.31 5274.47,-6662.54 5274.75,-6662.13 5275.00,-6661.71 5275.44,-6660.82 5275.62,-6660.36 5275.91,-6659.41 5276.02,-6658.92 5276.17,-6657.95 5276.25,-6656.96 5276.25,-6655.97 5276.20,-6654.98 5276.09,-6653.99 5275.76,-6652.04 5275.55,-6651.07 5275.18,-6649.63" via=":J0_10_0" tl="J0" linkIndex="0" dir="l" state="o"/>
    <connection from="218" to="229" fromLane="0" toLane="0" shape="5283.58,-6676.60 5281.21,-6669.55 5279.10,-6662.94 5277.08,-6656.30 5275.18,-6649.63" via=":J0_6_0" tl="J0" linkIndex="4" dir="s" state="o"/>
    <connection from="218" to="217" fromLane="0" toLane="0" shape="5283.58,-6676.60 5282.70,-6674.26 5282.10,-6672.89 5281.67,-6671.99 5281.20,-6671.11 5280.69,-6670.25 5280.14,-6669.42 5279.54,-6668.62 5278.89,-6667.86 5278.18,-6667.15 5277.42,-6666.51 5277.01,-6666.21 5276.16,-6665.69 5275.72,-6665.45 5275.27,-6665.24 5274.33,-6664.89 5273.86,-6664.75 5272.88,-6664.52 5271.40,-6664.33 5270.40,-6664.29 5269.40,-6664.30 5267.41,-6664.46 5266.42,-6664.59 5264.94,-6664.84 5262.49,-6665.36 5259.59,-6666.09 5255.73,-6667.15" via=":J0_7_0" tl="J0" linkIndex="3" dir="L" state="o"/>
    <connection from="219" to="230" fromLane="0" toLane="0" shape="5287.05,-6675.41 5284.70,-6668.42 5282.60,-6661.86 5280.60,-6655.28 5278.72,-6648.66" via=":J0_5_0" tl="J0" linkIndex="5" dir="s" state="O"/>
    <connection from="220" to="225" fromLane="0" toLane="0" shape="5290.51,-6674.21 5290.06,-6672.80 5289.68,-6671.37 5289.41,-6669.91 5289.31,-6668.92 5289.30,-6667.93 5289.42,-6666.95 5289.53,-6666.47 5289.68,-6666.00 5289.88,-6665.55 5290.12,-6665.11 5290.40,-6664.71 5290.72,-6664.33 5291.07,-6663.98 5291.45,-6663.66 5292.27,-6663.10 5293.14,-6662.65 5294.06,-6662.27 5295.47,-6661.80 5296.91,-6661.44 5298.85,-6661.05" via=":J0_3_0" tl="J0" linkIndex="7" dir="r" state="o"/>
    <connection from="220" to="231" fromLane="0" toLane="0" shape="5290.51,-6674.21 5288.14,-6667.16 5286.02,-6660.54 5284.02,-6653.89 5282.25,-6647.69" via=":J0_4_0" tl="J0" linkIndex="6" dir="s" state="o"/>
    <connection from="224" to="231" fromLane="0" toLane="0" shape="5298.22,-6657.44 5296.27,-6657.74 5294.80,-6657.91 5293.32,-6657.99 5291.85,-6657.97 5290.38,-6657.80 5289.42,-6657.58 5288.49,-6657.25 5287.61,-6656.81 5286.80,-6656.25 5286.06,-6655.60 5285.41,-6654.86 5285.11,-6654.46 5284.58,-6653.64 5283.89,-6652.33 5283.31,-6650.97 5282.82,-6649.57 5282.25,-6647.69" via=":J0_0_0" tl="J0" linkIndex="10" dir="r" state="o"/>
    <connection from="224" to="217" fromLane="0" toLane="0" shape="5298.22,-6657.44 5292.86,-6658.41 5287.50,-6659.45 5282.17,-6660.56 5276.85,-6661.74 5271.54,-6662.99 5266.26,-6664.31 5260.98,-6665.70 5255.73,-6667.15" via=":J0_1_0" tl="J0" linkIndex="9" dir="s" state="o"/>
    <connection from="224" to="221" fromLane="0" toLane="0" shape="5298.22,-6657.44 5294.31,-6658.16 5291.39,-6658.78 5288.98,-6659.38 5287.56,-6659.81 5286.61,-6660.12 5285.68,-6660.47 5284.77,-6660.86 5283.87,-6661.29 5283.01,-6661.77 5282.18,-6662.32 5281.78,-6662.62 5281.03,-6663.28 5280.69,-6663.63 5280.06,-6664.40 5279.78,-6664.81 5279.54,-6665.24 5279.12,-6666.14 5278.95,-6666.61 5278.70,-6667.58 5278.62,-6668.06 5278.52,-6669.05 5278.50,-6670.04 5278.55,-6671.04 5278.65,-6672.02 5278.81,-6673.01 5279.01,-6673.98 5279.38,-6675.42 5280.12,-6677.80" via=":J0_2_0" tl="J0" linkIndex="8" dir="l" state="o"/>
    <connection from="226" to="221" fromLane="0" toLane="0" shape="5271.65,-6650.60 5273.56,-6657.33 5275.59,-6664.02 5277.73,-6670.69 5280.12,-6677.80" via=":J0_14_0" tl="J0" linkIndex="12" dir="s" state="o"/>
    <connection from="226" to="225" fromLane="0" toLane="0" shape="5271.65,-6650.60 5272.07,-6652.03 5272.38,-6652.98 5273.10,-6654.83 5273.52,-6655.74 5273.97,-6656.62 5274.48,-6657.48 5275.04,-6658.30 5275.66,-6659.08 5275.99,-6659.45 5276.71,-6660.14 5277.09,-6660.46 5277.90,-6661.04 5278.32,-6661.30 5278.76,-6661.54 5279.67,-6661.94 5280.14,-6662.11 5281.09,-6662.39 5282.56,-6662.67 5283.55,-6662.77 5284.54,-6662.82 5286.53,-6662.80 5288.52,-6662.65 5290.99,-6662.35 5293.94,-6661.90 5298.85,-6661.05" via=":J0_15_0" tl="J0" linkIndex="11" dir="L" state="o"/>
    <connection from="227" to="222" fromLane="0" toLane="0" shape="5268.12,-6651.57 5270.01,-6658.24 5272.02,-6664.87 5274.28,-6671.95 5276.65,-6678.99" via=":J0_13_0" tl="J0" linkIndex="13" dir="s" state="O"/>
    <connection from="228" to="217" fromLane="0" toLane="0" shape="5264.58,-6652.54 5265.05,-6654.46 5265.32,-6655.91 5265.48,-6657.38 5265.51,-6658.37 5265.45,-6659.35 5265.28,-6660.32 5264.98,-6661.26 5264.54,-6662.14 5263.96,-6662.95 5263.28,-6663.66 5262.51,-6664.28 5261.69,-6664.82 5260.38,-6665.50 5259.01,-6666.08 5257.62,-6666.58 5255.73,-6667.15" via=":J0_11_0" tl="J0" linkIndex="15" dir="r" state="o"/>
    <connection from="228" to="223" fromLane="0" toLane="0" shape="5264.58,-6652.54 5266.49,-6659.26 5268.52,-6665.95 5270.80,-6673.08 5273.18,-6680.18" via=":J0_12_0" tl="J0" linkIndex="14" dir="s" state="o"/>

    <connection from=":J0_0" to="231" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_1" to="217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2" to="221" fromLane="0" toLane="0" via=":J0_16_0" dir="l" state="m"/>
    <connection from=":J0_16" to="221" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_3" to="225" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_4" to="231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5" to="230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_6" to="229" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_7" to="217" fromLane="0" toLane="0" via=":J0_17_0" dir="L" state="m"/>
    <connection from=":J0_17" to="217" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":J0_8" to="223" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_9" to="225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_10" to="229" fromLane="0" toLane="0" via=":J0_18_0" dir="l" state="m"/>
    <connection from=":J0_18" to="229" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J0_11" to="217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_12" to="223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_13" to="222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_14" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_15" to="225" fromLane="0" toLane="0" via=":J0_19_0" dir="L" state="m"/>
    <connection from=":J0_19" to="225" fromLane="0" toLane="0" dir="L" state="M"/>

</net>
