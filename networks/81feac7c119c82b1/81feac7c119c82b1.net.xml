<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="7699.55,2295.27,7936.50,2522.94" origBoundary="7699.54,2295.26,7936.51,2522.95" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7767.99,2407.18 7767.99,2407.18"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7767.89,2417.47 7767.89,2417.47"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7814.38,2362.47 7814.38,2362.47"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7817.81,2362.34 7817.81,2362.34"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7821.24,2362.22 7821.24,2362.22"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7810.95,2362.59 7810.95,2362.59"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7807.52,2362.71 7807.52,2362.71"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7804.09,2362.83 7804.09,2362.83"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7861.00,2405.19 7861.00,2405.19"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7861.43,2408.59 7861.43,2408.59"/>
    </edge>
    <edge id=":n29_0" function="internal">
        <lane id=":n29_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7861.86,2412.00 7861.86,2412.00"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7768.02,2403.75 7768.02,2403.75"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7860.58,2401.78 7860.58,2401.78"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7860.15,2398.38 7860.15,2398.38"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7859.72,2394.97 7859.72,2394.97"/>
    </edge>
    <edge id=":n37_0" function="internal">
        <lane id=":n37_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7818.06,2455.03 7818.06,2455.03"/>
    </edge>
    <edge id=":n39_0" function="internal">
        <lane id=":n39_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7814.65,2455.44 7814.65,2455.44"/>
    </edge>
    <edge id=":n41_0" function="internal">
        <lane id=":n41_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7811.24,2455.85 7811.24,2455.85"/>
    </edge>
    <edge id=":n42_0" function="internal">
        <lane id=":n42_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7821.47,2454.62 7821.47,2454.62"/>
    </edge>
    <edge id=":n44_0" function="internal">
        <lane id=":n44_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7824.87,2454.21 7824.87,2454.21"/>
    </edge>
    <edge id=":n46_0" function="internal">
        <lane id=":n46_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7828.28,2453.81 7828.28,2453.81"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7768.05,2400.32 7768.05,2400.32"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7767.95,2410.61 7767.95,2410.61"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7767.92,2414.04 7767.92,2414.04"/>
    </edge>

    <edge id="185" from="n0" to="n1" priority="2" spreadType="center">
        <lane id="185_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7699.65,2406.52 7767.99,2407.18"/>
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n2" to="n3" priority="2" spreadType="center">
        <lane id="186_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7699.68,2403.09 7768.02,2403.75"/>
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n4" to="n5" priority="2" spreadType="center">
        <lane id="187_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7699.71,2399.66 7768.05,2400.32"/>
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n6" to="n7" priority="2" spreadType="center">
        <lane id="188_0" index="0" disallow="pedestrian" speed="13.41" length="68.33" width="3.43" shape="7767.95,2410.61 7699.62,2409.95"/>
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n8" to="n9" priority="2" spreadType="center">
        <lane id="189_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7767.92,2414.04 7699.58,2413.38"/>
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n10" to="n11" priority="2" spreadType="center">
        <lane id="190_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7767.89,2417.47 7699.55,2416.81"/>
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n12" to="n13" priority="2" spreadType="center">
        <lane id="191_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7812.02,2295.51 7814.38,2362.47"/>
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n14" to="n15" priority="2" spreadType="center">
        <lane id="192_0" index="0" disallow="pedestrian" speed="20.12" length="66.99" width="3.43" shape="7815.45,2295.39 7817.81,2362.34"/>
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n16" to="n17" priority="2" spreadType="center">
        <lane id="193_0" index="0" disallow="pedestrian" speed="20.12" length="66.99" width="3.43" shape="7818.88,2295.27 7821.24,2362.22"/>
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="n18" to="n19" priority="2" spreadType="center">
        <lane id="194_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7810.95,2362.59 7808.59,2295.63"/>
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="n20" to="n21" priority="2" spreadType="center">
        <lane id="195_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7807.52,2362.71 7805.16,2295.75"/>
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="196" from="n22" to="n23" priority="2" spreadType="center">
        <lane id="196_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7804.09,2362.83 7801.73,2295.87"/>
        <param key="womd_lane_id" value="196"/>
    </edge>
    <edge id="197" from="n24" to="n25" priority="2" spreadType="center">
        <lane id="197_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7935.64,2395.78 7861.00,2405.19"/>
        <param key="womd_lane_id" value="197"/>
    </edge>
    <edge id="198" from="n26" to="n27" priority="2" spreadType="center">
        <lane id="198_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7936.07,2399.18 7861.43,2408.59"/>
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="199" from="n28" to="n29" priority="2" spreadType="center">
        <lane id="199_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7936.50,2402.59 7861.86,2412.00"/>
        <param key="womd_lane_id" value="199"/>
    </edge>
    <edge id="200" from="n30" to="n31" priority="2" spreadType="center">
        <lane id="200_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7860.58,2401.78 7935.22,2392.38"/>
        <param key="womd_lane_id" value="200"/>
    </edge>
    <edge id="201" from="n32" to="n33" priority="2" spreadType="center">
        <lane id="201_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7860.15,2398.38 7934.79,2388.97"/>
        <param key="womd_lane_id" value="201"/>
    </edge>
    <edge id="202" from="n34" to="n35" priority="2" spreadType="center">
        <lane id="202_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7859.72,2394.97 7934.36,2385.57"/>
        <param key="womd_lane_id" value="202"/>
    </edge>
    <edge id="203" from="n36" to="n37" priority="2" spreadType="center">
        <lane id="203_0" index="0" disallow="pedestrian" speed="20.12" length="67.58" width="3.43" shape="7826.10,2522.13 7818.06,2455.03"/>
        <param key="womd_lane_id" value="203"/>
    </edge>
    <edge id="204" from="n38" to="n39" priority="2" spreadType="center">
        <lane id="204_0" index="0" disallow="pedestrian" speed="20.12" length="67.57" width="3.43" shape="7822.69,2522.53 7814.65,2455.44"/>
        <param key="womd_lane_id" value="204"/>
    </edge>
    <edge id="205" from="n40" to="n41" priority="2" spreadType="center">
        <lane id="205_0" index="0" disallow="pedestrian" speed="20.12" length="67.57" width="3.43" shape="7819.28,2522.94 7811.24,2455.85"/>
        <param key="womd_lane_id" value="205"/>
    </edge>
    <edge id="206" from="n42" to="n43" priority="2" spreadType="center">
        <lane id="206_0" index="0" disallow="pedestrian" speed="20.12" length="67.58" width="3.43" shape="7821.47,2454.62 7829.50,2521.72"/>
        <param key="womd_lane_id" value="206"/>
    </edge>
    <edge id="207" from="n44" to="n45" priority="2" spreadType="center">
        <lane id="207_0" index="0" disallow="pedestrian" speed="20.12" length="67.58" width="3.43" shape="7824.87,2454.21 7832.91,2521.31"/>
        <param key="womd_lane_id" value="207"/>
    </edge>
    <edge id="208" from="n46" to="n47" priority="2" spreadType="center">
        <lane id="208_0" index="0" disallow="pedestrian" speed="20.12" length="67.57" width="3.43" shape="7828.28,2453.81 7836.32,2520.90"/>
        <param key="womd_lane_id" value="208"/>
    </edge>
    <edge id="209" from="n1" to="n30" priority="2" spreadType="center" shape="7767.99,2407.18 7773.48,2407.21 7779.46,2407.19 7784.95,2407.13 7790.94,2407.01 7796.43,2406.85 7802.41,2406.63 7808.39,2406.36 7814.37,2406.04 7819.85,2405.69 7825.82,2405.27 7831.79,2404.80 7837.76,2404.27 7843.72,2403.70 7849.18,2403.12 7855.13,2402.45 7860.58,2401.78">
        <lane id="209_0" index="0" disallow="pedestrian" speed="13.41" length="92.82" width="3.43" shape="7767.99,2407.18 7773.48,2407.21 7779.46,2407.19 7784.95,2407.13 7790.94,2407.01 7796.43,2406.85 7802.41,2406.63 7808.39,2406.36 7814.37,2406.04 7819.85,2405.69 7825.82,2405.27 7831.79,2404.80 7837.76,2404.27 7843.72,2403.70 7849.18,2403.12 7855.13,2402.45 7860.58,2401.78"/>
        <param key="womd_lane_id" value="209"/>
    </edge>
    <edge id="212" from="n3" to="n32" priority="2" spreadType="center" shape="7768.02,2403.75 7773.51,2403.78 7779.50,2403.76 7784.99,2403.70 7790.98,2403.57 7796.47,2403.42 7802.46,2403.20 7807.94,2402.95 7813.92,2402.63 7819.40,2402.28 7825.38,2401.86 7831.35,2401.39 7837.32,2400.87 7843.28,2400.29 7848.74,2399.72 7854.70,2399.04 7860.15,2398.38">
        <lane id="212_0" index="0" disallow="pedestrian" speed="13.41" length="92.36" width="3.43" shape="7768.02,2403.75 7773.51,2403.78 7779.50,2403.76 7784.99,2403.70 7790.98,2403.57 7796.47,2403.42 7802.46,2403.20 7807.94,2402.95 7813.92,2402.63 7819.40,2402.28 7825.38,2401.86 7831.35,2401.39 7837.32,2400.87 7843.28,2400.29 7848.74,2399.72 7854.70,2399.04 7860.15,2398.38"/>
        <param key="womd_lane_id" value="212"/>
    </edge>
    <edge id="215" from="n5" to="n22" priority="2" spreadType="center" shape="7768.05,2400.32 7771.05,2400.31 7773.55,2400.25 7776.04,2400.13 7778.53,2399.93 7780.52,2399.71 7782.50,2399.42 7784.46,2399.05 7786.40,2398.59 7788.32,2398.03 7789.73,2397.53 7791.11,2396.95 7792.46,2396.28 7793.75,2395.53 7794.99,2394.69 7796.16,2393.75 7797.25,2392.72 7798.25,2391.60 7799.15,2390.41 7799.96,2389.15 7800.68,2387.83 7801.30,2386.47 7801.84,2385.07 7802.31,2383.65 7802.82,2381.72 7803.23,2379.76 7803.55,2377.79 7803.79,2375.80 7804.00,2373.32 7804.12,2370.82 7804.17,2368.32 7804.16,2365.82 7804.09,2362.83">
        <lane id="215_0" index="0" disallow="pedestrian" speed="11.18" length="62.44" width="3.43" shape="7768.05,2400.32 7771.05,2400.31 7773.55,2400.25 7776.04,2400.13 7778.53,2399.93 7780.52,2399.71 7782.50,2399.42 7784.46,2399.05 7786.40,2398.59 7788.32,2398.03 7789.73,2397.53 7791.11,2396.95 7792.46,2396.28 7793.75,2395.53 7794.99,2394.69 7796.16,2393.75 7797.25,2392.72 7798.25,2391.60 7799.15,2390.41 7799.96,2389.15 7800.68,2387.83 7801.30,2386.47 7801.84,2385.07 7802.31,2383.65 7802.82,2381.72 7803.23,2379.76 7803.55,2377.79 7803.79,2375.80 7804.00,2373.32 7804.12,2370.82 7804.17,2368.32 7804.16,2365.82 7804.09,2362.83"/>
        <param key="womd_lane_id" value="215"/>
    </edge>
    <edge id="218" from="n13" to="n42" priority="2" spreadType="center" shape="7814.38,2362.47 7814.84,2373.95 7815.42,2385.43 7816.16,2397.40 7816.98,2408.87 7817.92,2420.32 7818.98,2431.77 7820.16,2443.20 7821.47,2454.62">
        <lane id="218_0" index="0" disallow="pedestrian" speed="20.12" length="92.45" width="3.43" shape="7814.38,2362.47 7814.84,2373.95 7815.42,2385.43 7816.16,2397.40 7816.98,2408.87 7817.92,2420.32 7818.98,2431.77 7820.16,2443.20 7821.47,2454.62"/>
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="221" from="n15" to="n44" priority="2" spreadType="center" shape="7817.81,2362.34 7818.27,2373.79 7818.85,2385.24 7819.58,2397.17 7820.40,2408.60 7821.34,2420.02 7822.40,2431.43 7823.57,2442.83 7824.87,2454.21">
        <lane id="221_0" index="0" disallow="pedestrian" speed="20.12" length="92.17" width="3.43" shape="7817.81,2362.34 7818.27,2373.79 7818.85,2385.24 7819.58,2397.17 7820.40,2408.60 7821.34,2420.02 7822.40,2431.43 7823.57,2442.83 7824.87,2454.21"/>
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="224" from="n17" to="n34" priority="2" spreadType="center" shape="7821.24,2362.22 7821.37,2365.22 7821.55,2367.71 7821.78,2370.19 7822.10,2372.67 7822.41,2374.64 7822.79,2376.60 7823.25,2378.55 7823.81,2380.46 7824.47,2382.35 7825.05,2383.73 7825.70,2385.08 7826.44,2386.38 7827.28,2387.62 7828.20,2388.80 7829.22,2389.90 7830.34,2390.90 7831.53,2391.80 7832.80,2392.60 7834.13,2393.29 7835.50,2393.88 7836.92,2394.37 7838.36,2394.78 7839.82,2395.10 7841.80,2395.42 7843.78,2395.64 7845.77,2395.76 7847.77,2395.80 7849.77,2395.78 7851.76,2395.71 7854.25,2395.54 7856.74,2395.32 7859.72,2394.97">
        <lane id="224_0" index="0" disallow="pedestrian" speed="11.18" length="61.42" width="3.43" shape="7821.24,2362.22 7821.37,2365.22 7821.55,2367.71 7821.78,2370.19 7822.10,2372.67 7822.41,2374.64 7822.79,2376.60 7823.25,2378.55 7823.81,2380.46 7824.47,2382.35 7825.05,2383.73 7825.70,2385.08 7826.44,2386.38 7827.28,2387.62 7828.20,2388.80 7829.22,2389.90 7830.34,2390.90 7831.53,2391.80 7832.80,2392.60 7834.13,2393.29 7835.50,2393.88 7836.92,2394.37 7838.36,2394.78 7839.82,2395.10 7841.80,2395.42 7843.78,2395.64 7845.77,2395.76 7847.77,2395.80 7849.77,2395.78 7851.76,2395.71 7854.25,2395.54 7856.74,2395.32 7859.72,2394.97"/>
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="227" from="n25" to="n6" priority="2" spreadType="center" shape="7861.00,2405.19 7855.56,2405.85 7849.61,2406.53 7843.66,2407.15 7837.70,2407.72 7831.74,2408.25 7825.77,2408.72 7819.80,2409.14 7814.32,2409.48 7808.34,2409.80 7802.36,2410.07 7796.38,2410.29 7790.90,2410.44 7784.91,2410.56 7779.42,2410.62 7773.44,2410.64 7767.95,2410.61">
        <lane id="227_0" index="0" disallow="pedestrian" speed="13.41" length="93.28" width="3.43" shape="7861.00,2405.19 7855.56,2405.85 7849.61,2406.53 7843.66,2407.15 7837.70,2407.72 7831.74,2408.25 7825.77,2408.72 7819.80,2409.14 7814.32,2409.48 7808.34,2409.80 7802.36,2410.07 7796.38,2410.29 7790.90,2410.44 7784.91,2410.56 7779.42,2410.62 7773.44,2410.64 7767.95,2410.61"/>
        <param key="womd_lane_id" value="227"/>
    </edge>
    <edge id="230" from="n27" to="n8" priority="2" spreadType="center" shape="7861.43,2408.59 7855.99,2409.26 7850.04,2409.93 7844.09,2410.55 7838.14,2411.13 7832.18,2411.65 7826.21,2412.12 7820.24,2412.54 7814.77,2412.89 7808.79,2413.21 7802.82,2413.48 7796.84,2413.70 7791.35,2413.86 7785.37,2413.98 7779.39,2414.05 7773.40,2414.07 7767.92,2414.04">
        <lane id="230_0" index="0" disallow="pedestrian" speed="13.41" length="93.74" width="3.43" shape="7861.43,2408.59 7855.99,2409.26 7850.04,2409.93 7844.09,2410.55 7838.14,2411.13 7832.18,2411.65 7826.21,2412.12 7820.24,2412.54 7814.77,2412.89 7808.79,2413.21 7802.82,2413.48 7796.84,2413.70 7791.35,2413.86 7785.37,2413.98 7779.39,2414.05 7773.40,2414.07 7767.92,2414.04"/>
        <param key="womd_lane_id" value="230"/>
    </edge>
    <edge id="233" from="n29" to="n46" priority="2" spreadType="center" shape="7861.86,2412.00 7858.91,2412.40 7855.97,2412.86 7853.53,2413.31 7851.10,2413.83 7848.69,2414.42 7846.78,2414.97 7844.89,2415.58 7843.03,2416.28 7841.21,2417.06 7839.87,2417.73 7838.15,2418.71 7836.91,2419.54 7835.72,2420.44 7834.60,2421.41 7833.55,2422.47 7832.59,2423.61 7831.71,2424.81 7830.93,2426.08 7830.24,2427.40 7829.65,2428.77 7829.14,2430.17 7828.59,2432.07 7828.27,2433.53 7827.94,2435.49 7827.71,2437.46 7827.58,2439.44 7827.51,2441.43 7827.51,2443.41 7827.59,2445.89 7827.74,2448.37 7827.96,2450.84 7828.28,2453.81">
        <lane id="233_0" index="0" disallow="pedestrian" speed="11.18" length="63.55" width="3.43" shape="7861.86,2412.00 7858.91,2412.40 7855.97,2412.86 7853.53,2413.31 7851.10,2413.83 7848.69,2414.42 7846.78,2414.97 7844.89,2415.58 7843.03,2416.28 7841.21,2417.06 7839.87,2417.73 7838.15,2418.71 7836.91,2419.54 7835.72,2420.44 7834.60,2421.41 7833.55,2422.47 7832.59,2423.61 7831.71,2424.81 7830.93,2426.08 7830.24,2427.40 7829.65,2428.77 7829.14,2430.17 7828.59,2432.07 7828.27,2433.53 7827.94,2435.49 7827.71,2437.46 7827.58,2439.44 7827.51,2441.43 7827.51,2443.41 7827.59,2445.89 7827.74,2448.37 7827.96,2450.84 7828.28,2453.81"/>
        <param key="womd_lane_id" value="233"/>
    </edge>
    <edge id="236" from="n37" to="n18" priority="2" spreadType="center" shape="7818.06,2455.03 7816.76,2443.64 7815.58,2432.23 7814.52,2420.81 7813.58,2409.38 7812.75,2397.94 7812.02,2386.00 7811.41,2374.04 7810.95,2362.59">
        <lane id="236_0" index="0" disallow="pedestrian" speed="20.12" length="92.74" width="3.43" shape="7818.06,2455.03 7816.76,2443.64 7815.58,2432.23 7814.52,2420.81 7813.58,2409.38 7812.75,2397.94 7812.02,2386.00 7811.41,2374.04 7810.95,2362.59"/>
        <param key="womd_lane_id" value="236"/>
    </edge>
    <edge id="239" from="n39" to="n20" priority="2" spreadType="center" shape="7814.65,2455.44 7813.35,2444.07 7812.18,2432.69 7811.12,2421.30 7810.14,2409.40 7809.32,2397.98 7808.59,2386.06 7807.98,2374.14 7807.52,2362.71">
        <lane id="239_0" index="0" disallow="pedestrian" speed="20.12" length="93.03" width="3.43" shape="7814.65,2455.44 7813.35,2444.07 7812.18,2432.69 7811.12,2421.30 7810.14,2409.40 7809.32,2397.98 7808.59,2386.06 7807.98,2374.14 7807.52,2362.71"/>
        <param key="womd_lane_id" value="239"/>
    </edge>
    <edge id="242" from="n41" to="n10" priority="2" spreadType="center" shape="7811.24,2455.85 7810.86,2452.89 7810.41,2449.94 7809.98,2447.50 7809.47,2445.07 7808.89,2442.65 7808.36,2440.73 7807.77,2438.84 7807.10,2436.97 7806.34,2435.13 7805.49,2433.34 7804.53,2431.59 7803.74,2430.33 7802.57,2428.72 7801.62,2427.58 7800.59,2426.50 7799.50,2425.48 7798.35,2424.54 7797.14,2423.67 7795.88,2422.87 7794.13,2421.93 7792.77,2421.30 7790.93,2420.57 7789.04,2419.95 7787.12,2419.43 7785.18,2418.99 7783.23,2418.62 7781.27,2418.32 7778.80,2418.03 7776.32,2417.81 7773.84,2417.65 7770.87,2417.53 7767.89,2417.47">
        <lane id="242_0" index="0" disallow="pedestrian" speed="11.18" length="66.57" width="3.43" shape="7811.24,2455.85 7810.86,2452.89 7810.41,2449.94 7809.98,2447.50 7809.47,2445.07 7808.89,2442.65 7808.36,2440.73 7807.77,2438.84 7807.10,2436.97 7806.34,2435.13 7805.49,2433.34 7804.53,2431.59 7803.74,2430.33 7802.57,2428.72 7801.62,2427.58 7800.59,2426.50 7799.50,2425.48 7798.35,2424.54 7797.14,2423.67 7795.88,2422.87 7794.13,2421.93 7792.77,2421.30 7790.93,2420.57 7789.04,2419.95 7787.12,2419.43 7785.18,2418.99 7783.23,2418.62 7781.27,2418.32 7778.80,2418.03 7776.32,2417.81 7773.84,2417.65 7770.87,2417.53 7767.89,2417.47"/>
        <param key="womd_lane_id" value="242"/>
    </edge>

    <junction id="n0" type="dead_end" x="7699.65" y="2406.52" incLanes="" intLanes="" shape="7699.64,2406.51 7699.66,2406.51 7699.66,2406.53 7699.64,2406.53" customShape="1"/>
    <junction id="n1" type="priority" x="7767.99" y="2407.18" incLanes="185_0" intLanes=":n1_0_0" shape="7767.98,2407.17 7768.00,2407.17 7768.00,2407.19 7767.98,2407.19" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="7767.89" y="2417.47" incLanes="242_0" intLanes=":n10_0_0" shape="7767.88,2417.46 7767.90,2417.46 7767.90,2417.48 7767.88,2417.48" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n11" type="dead_end" x="7699.55" y="2416.81" incLanes="190_0" intLanes="" shape="7699.54,2416.80 7699.56,2416.80 7699.56,2416.82 7699.54,2416.82" customShape="1"/>
    <junction id="n12" type="dead_end" x="7812.02" y="2295.51" incLanes="" intLanes="" shape="7812.01,2295.50 7812.03,2295.50 7812.03,2295.52 7812.01,2295.52" customShape="1"/>
    <junction id="n13" type="priority" x="7814.38" y="2362.47" incLanes="191_0" intLanes=":n13_0_0" shape="7814.37,2362.46 7814.39,2362.46 7814.39,2362.48 7814.37,2362.48" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n14" type="dead_end" x="7815.45" y="2295.39" incLanes="" intLanes="" shape="7815.44,2295.38 7815.46,2295.38 7815.46,2295.40 7815.44,2295.40" customShape="1"/>
    <junction id="n15" type="priority" x="7817.81" y="2362.34" incLanes="192_0" intLanes=":n15_0_0" shape="7817.80,2362.34 7817.82,2362.34 7817.82,2362.36 7817.80,2362.36" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n16" type="dead_end" x="7818.88" y="2295.27" incLanes="" intLanes="" shape="7818.87,2295.26 7818.89,2295.26 7818.89,2295.28 7818.87,2295.28" customShape="1"/>
    <junction id="n17" type="priority" x="7821.24" y="2362.22" incLanes="193_0" intLanes=":n17_0_0" shape="7821.23,2362.21 7821.25,2362.21 7821.25,2362.23 7821.23,2362.23" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n18" type="priority" x="7810.95" y="2362.59" incLanes="236_0" intLanes=":n18_0_0" shape="7810.94,2362.58 7810.96,2362.58 7810.96,2362.60 7810.94,2362.60" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n19" type="dead_end" x="7808.59" y="2295.63" incLanes="194_0" intLanes="" shape="7808.58,2295.62 7808.60,2295.62 7808.60,2295.64 7808.58,2295.64" customShape="1"/>
    <junction id="n2" type="dead_end" x="7699.68" y="2403.09" incLanes="" intLanes="" shape="7699.67,2403.08 7699.69,2403.08 7699.69,2403.10 7699.67,2403.10" customShape="1"/>
    <junction id="n20" type="priority" x="7807.52" y="2362.71" incLanes="239_0" intLanes=":n20_0_0" shape="7807.51,2362.70 7807.53,2362.70 7807.53,2362.72 7807.51,2362.72" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n21" type="dead_end" x="7805.16" y="2295.75" incLanes="195_0" intLanes="" shape="7805.15,2295.74 7805.17,2295.74 7805.17,2295.76 7805.15,2295.76" customShape="1"/>
    <junction id="n22" type="priority" x="7804.09" y="2362.83" incLanes="215_0" intLanes=":n22_0_0" shape="7804.08,2362.82 7804.10,2362.82 7804.10,2362.84 7804.08,2362.84" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n23" type="dead_end" x="7801.73" y="2295.87" incLanes="196_0" intLanes="" shape="7801.72,2295.86 7801.74,2295.86 7801.74,2295.88 7801.72,2295.88" customShape="1"/>
    <junction id="n24" type="dead_end" x="7935.64" y="2395.78" incLanes="" intLanes="" shape="7935.63,2395.77 7935.66,2395.77 7935.66,2395.79 7935.63,2395.79" customShape="1"/>
    <junction id="n25" type="priority" x="7861.00" y="2405.19" incLanes="197_0" intLanes=":n25_0_0" shape="7861.00,2405.18 7861.02,2405.18 7861.02,2405.20 7861.00,2405.20" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n26" type="dead_end" x="7936.07" y="2399.18" incLanes="" intLanes="" shape="7936.06,2399.17 7936.08,2399.17 7936.08,2399.19 7936.06,2399.19" customShape="1"/>
    <junction id="n27" type="priority" x="7861.43" y="2408.59" incLanes="198_0" intLanes=":n27_0_0" shape="7861.42,2408.58 7861.44,2408.58 7861.44,2408.60 7861.42,2408.60" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n28" type="dead_end" x="7936.50" y="2402.59" incLanes="" intLanes="" shape="7936.49,2402.58 7936.51,2402.58 7936.51,2402.60 7936.49,2402.60" customShape="1"/>
    <junction id="n29" type="priority" x="7861.86" y="2412.00" incLanes="199_0" intLanes=":n29_0_0" shape="7861.85,2411.98 7861.87,2411.98 7861.87,2412.00 7861.85,2412.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="7768.02" y="2403.75" incLanes="186_0" intLanes=":n3_0_0" shape="7768.01,2403.74 7768.03,2403.74 7768.03,2403.76 7768.01,2403.76" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="7860.58" y="2401.78" incLanes="209_0" intLanes=":n30_0_0" shape="7860.57,2401.77 7860.59,2401.77 7860.59,2401.79 7860.57,2401.79" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n31" type="dead_end" x="7935.22" y="2392.38" incLanes="200_0" intLanes="" shape="7935.21,2392.36 7935.23,2392.36 7935.23,2392.38 7935.21,2392.38" customShape="1"/>
    <junction id="n32" type="priority" x="7860.15" y="2398.38" incLanes="212_0" intLanes=":n32_0_0" shape="7860.14,2398.37 7860.16,2398.37 7860.16,2398.39 7860.14,2398.39" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n33" type="dead_end" x="7934.79" y="2388.97" incLanes="201_0" intLanes="" shape="7934.78,2388.96 7934.80,2388.96 7934.80,2388.98 7934.78,2388.98" customShape="1"/>
    <junction id="n34" type="priority" x="7859.72" y="2394.97" incLanes="224_0" intLanes=":n34_0_0" shape="7859.71,2394.96 7859.73,2394.96 7859.73,2394.98 7859.71,2394.98" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n35" type="dead_end" x="7934.36" y="2385.57" incLanes="202_0" intLanes="" shape="7934.35,2385.56 7934.37,2385.56 7934.37,2385.58 7934.35,2385.58" customShape="1"/>
    <junction id="n36" type="dead_end" x="7826.10" y="2522.13" incLanes="" intLanes="" shape="7826.09,2522.12 7826.11,2522.12 7826.11,2522.14 7826.09,2522.14" customShape="1"/>
    <junction id="n37" type="priority" x="7818.06" y="2455.03" incLanes="203_0" intLanes=":n37_0_0" shape="7818.05,2455.02 7818.07,2455.02 7818.07,2455.04 7818.05,2455.04" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n38" type="dead_end" x="7822.69" y="2522.53" incLanes="" intLanes="" shape="7822.68,2522.52 7822.70,2522.52 7822.70,2522.54 7822.68,2522.54" customShape="1"/>
    <junction id="n39" type="priority" x="7814.65" y="2455.44" incLanes="204_0" intLanes=":n39_0_0" shape="7814.64,2455.43 7814.66,2455.43 7814.66,2455.45 7814.64,2455.45" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="dead_end" x="7699.71" y="2399.66" incLanes="" intLanes="" shape="7699.70,2399.65 7699.72,2399.65 7699.72,2399.67 7699.70,2399.67" customShape="1"/>
    <junction id="n40" type="dead_end" x="7819.28" y="2522.94" incLanes="" intLanes="" shape="7819.27,2522.93 7819.29,2522.93 7819.29,2522.95 7819.27,2522.95" customShape="1"/>
    <junction id="n41" type="priority" x="7811.24" y="2455.85" incLanes="205_0" intLanes=":n41_0_0" shape="7811.24,2455.84 7811.25,2455.84 7811.25,2455.86 7811.24,2455.86" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n42" type="priority" x="7821.47" y="2454.62" incLanes="218_0" intLanes=":n42_0_0" shape="7821.46,2454.61 7821.48,2454.61 7821.48,2454.63 7821.46,2454.63" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n43" type="dead_end" x="7829.50" y="2521.72" incLanes="206_0" intLanes="" shape="7829.49,2521.71 7829.51,2521.71 7829.51,2521.73 7829.49,2521.73" customShape="1"/>
    <junction id="n44" type="priority" x="7824.87" y="2454.21" incLanes="221_0" intLanes=":n44_0_0" shape="7824.86,2454.20 7824.88,2454.20 7824.88,2454.22 7824.86,2454.22" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n45" type="dead_end" x="7832.91" y="2521.31" incLanes="207_0" intLanes="" shape="7832.90,2521.30 7832.92,2521.30 7832.92,2521.32 7832.90,2521.32" customShape="1"/>
    <junction id="n46" type="priority" x="7828.28" y="2453.81" incLanes="233_0" intLanes=":n46_0_0" shape="7828.27,2453.80 7828.29,2453.80 7828.29,2453.82 7828.27,2453.82" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n47" type="dead_end" x="7836.32" y="2520.90" incLanes="208_0" intLanes="" shape="7836.31,2520.89 7836.33,2520.89 7836.33,2520.91 7836.31,2520.91" customShape="1"/>
    <junction id="n5" type="priority" x="7768.05" y="2400.32" incLanes="187_0" intLanes=":n5_0_0" shape="7768.04,2400.31 7768.06,2400.31 7768.06,2400.33 7768.04,2400.33" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="7767.95" y="2410.61" incLanes="227_0" intLanes=":n6_0_0" shape="7767.94,2410.60 7767.96,2410.60 7767.96,2410.62 7767.94,2410.62" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n7" type="dead_end" x="7699.62" y="2409.95" incLanes="188_0" intLanes="" shape="7699.60,2409.94 7699.62,2409.94 7699.62,2409.96 7699.60,2409.96" customShape="1"/>
    <junction id="n8" type="priority" x="7767.92" y="2414.04" incLanes="230_0" intLanes=":n8_0_0" shape="7767.91,2414.03 7767.93,2414.03 7767.93,2414.05 7767.91,2414.05" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n9" type="dead_end" x="7699.58" y="2413.38" incLanes="189_0" intLanes="" shape="7699.57,2413.37 7699.59,2413.37 7699.59,2413.39 7699.57,2413.39" customShape="1"/>

    <connection from="185" to="209" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="186" to="212" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="187" to="215" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="191" to="218" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="192" to="221" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="193" to="224" fromLane="0" toLane="0" via=":n17_0_0" dir="s" state="M"/>
    <connection from="197" to="227" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="198" to="230" fromLane="0" toLane="0" via=":n27_0_0" dir="s" state="M"/>
    <connection from="199" to="233" fromLane="0" toLane="0" via=":n29_0_0" dir="s" state="M"/>
    <connection from="203" to="236" fromLane="0" toLane="0" via=":n37_0_0" dir="s" state="M"/>
    <connection from="204" to="239" fromLane="0" toLane="0" via=":n39_0_0" dir="s" state="M"/>
    <connection from="205" to="242" fromLane="0" toLane="0" via=":n41_0_0" dir="s" state="M"/>
    <connection from="209" to="200" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="M"/>
    <connection from="212" to="201" fromLane="0" toLane="0" via=":n32_0_0" dir="s" state="M"/>
    <connection from="215" to="196" fromLane="0" toLane="0" via=":n22_0_0" dir="s" state="M"/>
    <connection from="218" to="206" fromLane="0" toLane="0" via=":n42_0_0" dir="s" state="M"/>
    <connection from="221" to="207" fromLane="0" toLane="0" via=":n44_0_0" dir="s" state="M"/>
    <connection from="224" to="202" fromLane="0" toLane="0" via=":n34_0_0" dir="s" state="M"/>
    <connection from="227" to="188" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="230" to="189" fromLane="0" toLane="0" via=":n8_0_0" dir="s" state="M"/>
    <connection from="233" to="208" fromLane="0" toLane="0" via=":n46_0_0" dir="s" state="M"/>
    <connection from="236" to="194" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="239" to="195" fromLane="0" toLane="0" via=":n20_0_0" dir="s" state="M"/>
    <connection from="242" to="190" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>

    <connection from=":n1_0" to="209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_0" to="190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_0" to="218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_0" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_0" to="224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_0" to="194" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_0" to="195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_0" to="196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_0" to="227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n27_0" to="230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n29_0" to="233" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="212" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_0" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_0" to="201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_0" to="202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n37_0" to="236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n39_0" to="239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_0" to="242" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_0" to="206" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_0" to="207" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n46_0" to="208" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="215" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_0" to="189" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
