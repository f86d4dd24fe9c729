<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="7703.17,2299.14,7932.35,2519.15" origBoundary="7703.16,2299.13,7932.36,2519.16" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7771.57,2407.21 7771.57,2407.21"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7817.94,2366.10 7817.94,2366.10"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7817.94,2366.10 7817.94,2366.10"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7811.08,2366.34 7811.08,2366.34"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7807.65,2366.46 7807.65,2366.46"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7807.65,2366.46 7807.65,2366.46"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7857.28,2405.66 7857.28,2405.66"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7857.71,2409.06 7857.71,2409.06"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7857.71,2409.06 7857.71,2409.06"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7856.85,2402.25 7856.85,2402.25"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7856.42,2398.85 7856.42,2398.85"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7856.42,2398.85 7856.42,2398.85"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7817.65,2451.65 7817.65,2451.65"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7814.25,2452.05 7814.25,2452.05"/>
    </edge>
    <edge id=":n27_1" function="internal">
        <lane id=":n27_1_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7814.25,2452.05 7814.25,2452.05"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7821.06,2451.24 7821.06,2451.24"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7771.61,2403.78 7771.61,2403.78"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7771.61,2403.78 7771.61,2403.78"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.43" shape="7824.47,2450.83 7824.47,2450.83"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7824.47,2450.83 7824.47,2450.83"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7771.54,2410.64 7771.54,2410.64"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" disallow="pedestrian" speed="12.29" length="0.10" width="3.43" shape="7771.51,2414.08 7771.51,2414.08"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.43" shape="7771.51,2414.08 7771.51,2414.08"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" disallow="pedestrian" speed="20.12" length="0.10" width="3.43" shape="7814.51,2366.22 7814.51,2366.22"/>
    </edge>

    <edge id="185" from="n0" to="n1" priority="2" spreadType="center">
        <lane id="185_0" index="0" disallow="pedestrian" speed="13.41" length="68.33" width="3.43" shape="7703.24,2406.55 7771.57,2407.21"/>
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n2" to="n3" priority="2" spreadType="center">
        <lane id="186_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7703.27,2403.12 7771.61,2403.78"/>
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n4" to="n5" priority="2" spreadType="center">
        <lane id="187_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7771.54,2410.64 7703.20,2409.98"/>
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n6" to="n7" priority="2" spreadType="center">
        <lane id="188_0" index="0" disallow="pedestrian" speed="13.41" length="68.34" width="3.43" shape="7771.51,2414.08 7703.17,2413.42"/>
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n8" to="n9" priority="2" spreadType="center">
        <lane id="189_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7812.15,2299.26 7814.51,2366.22"/>
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n10" to="n11" priority="2" spreadType="center">
        <lane id="190_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7815.58,2299.14 7817.94,2366.10"/>
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n12" to="n13" priority="2" spreadType="center">
        <lane id="191_0" index="0" disallow="pedestrian" speed="20.12" length="67.00" width="3.43" shape="7811.08,2366.34 7808.72,2299.38"/>
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n14" to="n15" priority="2" spreadType="center">
        <lane id="192_0" index="0" disallow="pedestrian" speed="20.12" length="66.99" width="3.43" shape="7807.65,2366.46 7805.29,2299.51"/>
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n16" to="n17" priority="2" spreadType="center">
        <lane id="193_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7931.92,2396.25 7857.28,2405.66"/>
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="n18" to="n19" priority="2" spreadType="center">
        <lane id="194_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7932.35,2399.65 7857.71,2409.06"/>
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="n20" to="n21" priority="2" spreadType="center">
        <lane id="195_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7856.85,2402.25 7931.49,2392.84"/>
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="196" from="n22" to="n23" priority="2" spreadType="center">
        <lane id="196_0" index="0" disallow="pedestrian" speed="13.41" length="75.23" width="3.43" shape="7856.42,2398.85 7931.06,2389.44"/>
        <param key="womd_lane_id" value="196"/>
    </edge>
    <edge id="197" from="n24" to="n25" priority="2" spreadType="center">
        <lane id="197_0" index="0" disallow="pedestrian" speed="20.12" length="67.57" width="3.43" shape="7825.69,2518.74 7817.65,2451.65"/>
        <param key="womd_lane_id" value="197"/>
    </edge>
    <edge id="198" from="n26" to="n27" priority="2" spreadType="center">
        <lane id="198_0" index="0" disallow="pedestrian" speed="20.12" length="67.58" width="3.43" shape="7822.28,2519.15 7814.25,2452.05"/>
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="199" from="n28" to="n29" priority="2" spreadType="center">
        <lane id="199_0" index="0" disallow="pedestrian" speed="20.12" length="67.57" width="3.43" shape="7821.06,2451.24 7829.10,2518.33"/>
        <param key="womd_lane_id" value="199"/>
    </edge>
    <edge id="200" from="n30" to="n31" priority="2" spreadType="center">
        <lane id="200_0" index="0" disallow="pedestrian" speed="20.12" length="67.57" width="3.43" shape="7824.47,2450.83 7832.50,2517.92"/>
        <param key="womd_lane_id" value="200"/>
    </edge>
    <edge id="201" from="n1" to="n20" priority="2" spreadType="center" shape="7771.57,2407.21 7776.57,2407.24 7782.07,2407.23 7787.07,2407.17 7792.57,2407.06 7797.57,2406.92 7803.06,2406.72 7808.55,2406.48 7814.05,2406.18 7819.53,2405.84 7825.02,2405.45 7830.50,2405.01 7835.48,2404.58 7840.96,2404.05 7846.42,2403.48 7851.89,2402.86 7856.85,2402.25">
        <lane id="201_0" index="0" disallow="pedestrian" speed="13.41" length="85.49" width="3.43" shape="7771.57,2407.21 7776.57,2407.24 7782.07,2407.23 7787.07,2407.17 7792.57,2407.06 7797.57,2406.92 7803.06,2406.72 7808.55,2406.48 7814.05,2406.18 7819.53,2405.84 7825.02,2405.45 7830.50,2405.01 7835.48,2404.58 7840.96,2404.05 7846.42,2403.48 7851.89,2402.86 7856.85,2402.25"/>
        <param key="womd_lane_id" value="201"/>
    </edge>
    <edge id="204" from="n3" to="n22" priority="2" spreadType="center" shape="7771.61,2403.78 7776.58,2403.81 7782.05,2403.80 7787.02,2403.74 7792.49,2403.63 7797.46,2403.49 7802.92,2403.29 7808.39,2403.05 7813.85,2402.76 7819.31,2402.42 7824.76,2402.03 7830.21,2401.59 7835.17,2401.16 7840.61,2400.64 7846.05,2400.07 7851.49,2399.45 7856.42,2398.85">
        <lane id="204_0" index="0" disallow="pedestrian" speed="13.41" length="85.02" width="3.43" shape="7771.61,2403.78 7776.58,2403.81 7782.05,2403.80 7787.02,2403.74 7792.49,2403.63 7797.46,2403.49 7802.92,2403.29 7808.39,2403.05 7813.85,2402.76 7819.31,2402.42 7824.76,2402.03 7830.21,2401.59 7835.17,2401.16 7840.61,2400.64 7846.05,2400.07 7851.49,2399.45 7856.42,2398.85"/>
        <param key="womd_lane_id" value="204"/>
    </edge>
    <edge id="207" from="n3" to="n14" priority="2" spreadType="center" shape="7771.61,2403.78 7774.60,2403.78 7777.09,2403.72 7779.58,2403.60 7782.06,2403.40 7784.04,2403.18 7786.02,2402.90 7787.98,2402.53 7789.92,2402.08 7791.83,2401.52 7793.24,2401.02 7794.62,2400.45 7795.97,2399.79 7797.26,2399.05 7798.50,2398.21 7799.67,2397.28 7800.76,2396.26 7801.77,2395.15 7802.68,2393.96 7803.49,2392.71 7804.21,2391.40 7804.84,2390.04 7805.55,2388.18 7805.99,2386.75 7806.48,2384.82 7806.87,2382.86 7807.17,2380.89 7807.40,2378.91 7807.56,2376.92 7807.68,2374.43 7807.73,2371.94 7807.73,2369.45 7807.65,2366.46">
        <lane id="207_0" index="0" disallow="pedestrian" speed="11.18" length="62.30" width="3.43" shape="7771.61,2403.78 7774.60,2403.78 7777.09,2403.72 7779.58,2403.60 7782.06,2403.40 7784.04,2403.18 7786.02,2402.90 7787.98,2402.53 7789.92,2402.08 7791.83,2401.52 7793.24,2401.02 7794.62,2400.45 7795.97,2399.79 7797.26,2399.05 7798.50,2398.21 7799.67,2397.28 7800.76,2396.26 7801.77,2395.15 7802.68,2393.96 7803.49,2392.71 7804.21,2391.40 7804.84,2390.04 7805.55,2388.18 7805.99,2386.75 7806.48,2384.82 7806.87,2382.86 7807.17,2380.89 7807.40,2378.91 7807.56,2376.92 7807.68,2374.43 7807.73,2371.94 7807.73,2369.45 7807.65,2366.46"/>
        <param key="womd_lane_id" value="207"/>
    </edge>
    <edge id="210" from="n9" to="n28" priority="2" spreadType="center" shape="7814.51,2366.22 7814.93,2376.68 7815.49,2387.64 7816.17,2398.60 7816.92,2409.04 7817.82,2419.98 7818.79,2430.41 7819.87,2440.83 7821.06,2451.24">
        <lane id="210_0" index="0" disallow="pedestrian" speed="20.12" length="85.30" width="3.43" shape="7814.51,2366.22 7814.93,2376.68 7815.49,2387.64 7816.17,2398.60 7816.92,2409.04 7817.82,2419.98 7818.79,2430.41 7819.87,2440.83 7821.06,2451.24"/>
        <param key="womd_lane_id" value="210"/>
    </edge>
    <edge id="213" from="n11" to="n30" priority="2" spreadType="center" shape="7817.94,2366.10 7818.36,2376.53 7818.92,2387.45 7819.59,2398.37 7820.34,2408.78 7821.24,2419.68 7822.20,2430.07 7823.28,2440.46 7824.47,2450.83">
        <lane id="213_0" index="0" disallow="pedestrian" speed="20.12" length="85.01" width="3.43" shape="7817.94,2366.10 7818.36,2376.53 7818.92,2387.45 7819.59,2398.37 7820.34,2408.78 7821.24,2419.68 7822.20,2430.07 7823.28,2440.46 7824.47,2450.83"/>
        <param key="womd_lane_id" value="213"/>
    </edge>
    <edge id="216" from="n11" to="n22" priority="2" spreadType="center" shape="7817.94,2366.10 7818.08,2369.09 7818.25,2371.58 7818.49,2374.07 7818.73,2376.05 7819.03,2378.02 7819.39,2379.99 7819.83,2381.94 7820.36,2383.86 7821.00,2385.76 7821.55,2387.15 7822.18,2388.51 7822.89,2389.82 7823.69,2391.09 7824.59,2392.29 7825.58,2393.42 7826.66,2394.45 7827.83,2395.39 7829.07,2396.22 7830.38,2396.95 7831.74,2397.57 7833.15,2398.09 7834.58,2398.52 7836.04,2398.87 7838.00,2399.23 7839.99,2399.47 7841.98,2399.61 7843.98,2399.67 7845.97,2399.67 7848.47,2399.58 7850.96,2399.42 7853.44,2399.19 7856.42,2398.85">
        <lane id="216_0" index="0" disallow="pedestrian" speed="11.18" length="61.41" width="3.43" shape="7817.94,2366.10 7818.08,2369.09 7818.25,2371.58 7818.49,2374.07 7818.73,2376.05 7819.03,2378.02 7819.39,2379.99 7819.83,2381.94 7820.36,2383.86 7821.00,2385.76 7821.55,2387.15 7822.18,2388.51 7822.89,2389.82 7823.69,2391.09 7824.59,2392.29 7825.58,2393.42 7826.66,2394.45 7827.83,2395.39 7829.07,2396.22 7830.38,2396.95 7831.74,2397.57 7833.15,2398.09 7834.58,2398.52 7836.04,2398.87 7838.00,2399.23 7839.99,2399.47 7841.98,2399.61 7843.98,2399.67 7845.97,2399.67 7848.47,2399.58 7850.96,2399.42 7853.44,2399.19 7856.42,2398.85"/>
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="219" from="n17" to="n4" priority="2" spreadType="center" shape="7857.28,2405.66 7852.32,2406.26 7846.86,2406.88 7841.39,2407.46 7835.92,2407.98 7830.94,2408.42 7825.46,2408.86 7819.98,2409.25 7814.49,2409.59 7809.00,2409.89 7803.51,2410.14 7798.02,2410.34 7793.03,2410.48 7787.53,2410.59 7782.03,2410.66 7776.54,2410.67 7771.54,2410.64">
        <lane id="219_0" index="0" disallow="pedestrian" speed="13.41" length="85.95" width="3.43" shape="7857.28,2405.66 7852.32,2406.26 7846.86,2406.88 7841.39,2407.46 7835.92,2407.98 7830.94,2408.42 7825.46,2408.86 7819.98,2409.25 7814.49,2409.59 7809.00,2409.89 7803.51,2410.14 7798.02,2410.34 7793.03,2410.48 7787.53,2410.59 7782.03,2410.66 7776.54,2410.67 7771.54,2410.64"/>
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="222" from="n19" to="n6" priority="2" spreadType="center" shape="7857.71,2409.06 7852.75,2409.66 7847.29,2410.29 7841.83,2410.86 7836.36,2411.39 7830.88,2411.87 7825.41,2412.30 7819.93,2412.69 7814.44,2413.03 7808.96,2413.32 7803.47,2413.57 7797.98,2413.77 7792.98,2413.92 7787.49,2414.03 7782.00,2414.09 7776.50,2414.10 7771.51,2414.08">
        <lane id="222_0" index="0" disallow="pedestrian" speed="13.41" length="86.41" width="3.43" shape="7857.71,2409.06 7852.75,2409.66 7847.29,2410.29 7841.83,2410.86 7836.36,2411.39 7830.88,2411.87 7825.41,2412.30 7819.93,2412.69 7814.44,2413.03 7808.96,2413.32 7803.47,2413.57 7797.98,2413.77 7792.98,2413.92 7787.49,2414.03 7782.00,2414.09 7776.50,2414.10 7771.51,2414.08"/>
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="225" from="n19" to="n30" priority="2" spreadType="center" shape="7857.71,2409.06 7854.75,2409.46 7852.29,2409.85 7849.84,2410.29 7847.40,2410.80 7844.98,2411.39 7843.06,2411.93 7841.16,2412.54 7839.29,2413.23 7837.46,2414.01 7836.12,2414.67 7834.39,2415.65 7833.14,2416.47 7831.94,2417.37 7830.81,2418.34 7829.76,2419.40 7828.78,2420.54 7827.90,2421.74 7827.12,2423.01 7826.43,2424.34 7825.83,2425.71 7825.32,2427.11 7824.77,2429.03 7824.45,2430.49 7824.12,2432.45 7823.89,2434.43 7823.75,2436.42 7823.69,2438.41 7823.69,2440.40 7823.78,2442.89 7823.93,2445.38 7824.14,2447.86 7824.47,2450.83">
        <lane id="225_0" index="0" disallow="pedestrian" speed="11.18" length="63.26" width="3.43" shape="7857.71,2409.06 7854.75,2409.46 7852.29,2409.85 7849.84,2410.29 7847.40,2410.80 7844.98,2411.39 7843.06,2411.93 7841.16,2412.54 7839.29,2413.23 7837.46,2414.01 7836.12,2414.67 7834.39,2415.65 7833.14,2416.47 7831.94,2417.37 7830.81,2418.34 7829.76,2419.40 7828.78,2420.54 7827.90,2421.74 7827.12,2423.01 7826.43,2424.34 7825.83,2425.71 7825.32,2427.11 7824.77,2429.03 7824.45,2430.49 7824.12,2432.45 7823.89,2434.43 7823.75,2436.42 7823.69,2438.41 7823.69,2440.40 7823.78,2442.89 7823.93,2445.38 7824.14,2447.86 7824.47,2450.83"/>
        <param key="womd_lane_id" value="225"/>
    </edge>
    <edge id="228" from="n25" to="n12" priority="2" spreadType="center" shape="7817.65,2451.65 7816.47,2441.26 7815.34,2430.38 7814.38,2419.97 7813.48,2409.06 7812.73,2398.64 7812.06,2387.71 7811.50,2376.78 7811.08,2366.34">
        <lane id="228_0" index="0" disallow="pedestrian" speed="20.12" length="85.59" width="3.43" shape="7817.65,2451.65 7816.47,2441.26 7815.34,2430.38 7814.38,2419.97 7813.48,2409.06 7812.73,2398.64 7812.06,2387.71 7811.50,2376.78 7811.08,2366.34"/>
        <param key="womd_lane_id" value="228"/>
    </edge>
    <edge id="231" from="n27" to="n14" priority="2" spreadType="center" shape="7814.25,2452.05 7813.05,2441.64 7811.92,2430.71 7810.96,2420.27 7810.06,2409.33 7809.27,2398.37 7808.63,2387.90 7808.08,2376.94 7807.65,2366.46">
        <lane id="231_0" index="0" disallow="pedestrian" speed="20.12" length="85.87" width="3.43" shape="7814.25,2452.05 7813.05,2441.64 7811.92,2430.71 7810.96,2420.27 7810.06,2409.33 7809.27,2398.37 7808.63,2387.90 7808.08,2376.94 7807.65,2366.46"/>
        <param key="womd_lane_id" value="231"/>
    </edge>
    <edge id="234" from="n27" to="n6" priority="2" spreadType="center" shape="7814.25,2452.05 7813.86,2449.09 7813.41,2446.14 7812.97,2443.68 7812.46,2441.25 7811.88,2438.83 7811.35,2436.91 7810.74,2435.01 7810.06,2433.14 7809.30,2431.30 7808.65,2429.95 7807.71,2428.20 7806.92,2426.93 7805.76,2425.31 7804.81,2424.15 7803.79,2423.06 7802.70,2422.04 7801.55,2421.09 7800.34,2420.21 7799.08,2419.42 7797.32,2418.47 7795.97,2417.84 7794.11,2417.11 7792.70,2416.64 7790.78,2416.09 7788.84,2415.64 7786.88,2415.26 7784.92,2414.95 7782.45,2414.65 7779.97,2414.42 7777.48,2414.26 7774.50,2414.13 7771.51,2414.08">
        <lane id="234_0" index="0" disallow="pedestrian" speed="11.18" length="65.73" width="3.43" shape="7814.25,2452.05 7813.86,2449.09 7813.41,2446.14 7812.97,2443.68 7812.46,2441.25 7811.88,2438.83 7811.35,2436.91 7810.74,2435.01 7810.06,2433.14 7809.30,2431.30 7808.65,2429.95 7807.71,2428.20 7806.92,2426.93 7805.76,2425.31 7804.81,2424.15 7803.79,2423.06 7802.70,2422.04 7801.55,2421.09 7800.34,2420.21 7799.08,2419.42 7797.32,2418.47 7795.97,2417.84 7794.11,2417.11 7792.70,2416.64 7790.78,2416.09 7788.84,2415.64 7786.88,2415.26 7784.92,2414.95 7782.45,2414.65 7779.97,2414.42 7777.48,2414.26 7774.50,2414.13 7771.51,2414.08"/>
        <param key="womd_lane_id" value="234"/>
    </edge>

    <junction id="n0" type="dead_end" x="7703.24" y="2406.55" incLanes="" intLanes="" shape="7703.23,2406.54 7703.25,2406.54 7703.25,2406.56 7703.23,2406.56" customShape="1"/>
    <junction id="n1" type="priority" x="7771.57" y="2407.21" incLanes="185_0" intLanes=":n1_0_0" shape="7771.56,2407.20 7771.58,2407.20 7771.58,2407.22 7771.56,2407.22" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n10" type="dead_end" x="7815.58" y="2299.14" incLanes="" intLanes="" shape="7815.57,2299.13 7815.59,2299.13 7815.59,2299.15 7815.57,2299.15" customShape="1"/>
    <junction id="n11" type="priority" x="7817.94" y="2366.10" incLanes="190_0" intLanes=":n11_0_0 :n11_1_0" shape="7817.93,2366.09 7817.95,2366.09 7817.95,2366.11 7817.93,2366.11" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n12" type="priority" x="7811.08" y="2366.34" incLanes="228_0" intLanes=":n12_0_0" shape="7811.07,2366.33 7811.09,2366.33 7811.09,2366.35 7811.07,2366.35" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n13" type="dead_end" x="7808.72" y="2299.38" incLanes="191_0" intLanes="" shape="7808.71,2299.38 7808.73,2299.38 7808.73,2299.40 7808.71,2299.40" customShape="1"/>
    <junction id="n14" type="priority" x="7807.65" y="2366.46" incLanes="207_0 231_0" intLanes=":n14_0_0 :n14_1_0" shape="7807.64,2366.45 7807.66,2366.45 7807.66,2366.47 7807.64,2366.47" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n15" type="dead_end" x="7805.29" y="2299.51" incLanes="192_0" intLanes="" shape="7805.28,2299.50 7805.30,2299.50 7805.30,2299.52 7805.28,2299.52" customShape="1"/>
    <junction id="n16" type="dead_end" x="7931.92" y="2396.25" incLanes="" intLanes="" shape="7931.91,2396.24 7931.93,2396.24 7931.93,2396.26 7931.91,2396.26" customShape="1"/>
    <junction id="n17" type="priority" x="7857.28" y="2405.66" incLanes="193_0" intLanes=":n17_0_0" shape="7857.27,2405.65 7857.29,2405.65 7857.29,2405.67 7857.27,2405.67" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n18" type="dead_end" x="7932.35" y="2399.65" incLanes="" intLanes="" shape="7932.34,2399.64 7932.36,2399.64 7932.36,2399.66 7932.34,2399.66" customShape="1"/>
    <junction id="n19" type="priority" x="7857.71" y="2409.06" incLanes="194_0" intLanes=":n19_0_0 :n19_1_0" shape="7857.70,2409.05 7857.72,2409.05 7857.72,2409.07 7857.70,2409.07" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n2" type="dead_end" x="7703.27" y="2403.12" incLanes="" intLanes="" shape="7703.26,2403.11 7703.28,2403.11 7703.28,2403.13 7703.26,2403.13" customShape="1"/>
    <junction id="n20" type="priority" x="7856.85" y="2402.25" incLanes="201_0" intLanes=":n20_0_0" shape="7856.84,2402.24 7856.86,2402.24 7856.86,2402.26 7856.84,2402.26" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n21" type="dead_end" x="7931.49" y="2392.84" incLanes="195_0" intLanes="" shape="7931.48,2392.83 7931.50,2392.83 7931.50,2392.85 7931.48,2392.85" customShape="1"/>
    <junction id="n22" type="priority" x="7856.42" y="2398.85" incLanes="216_0 204_0" intLanes=":n22_0_0 :n22_1_0" shape="7856.41,2398.84 7856.43,2398.84 7856.43,2398.86 7856.41,2398.86" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n23" type="dead_end" x="7931.06" y="2389.44" incLanes="196_0" intLanes="" shape="7931.05,2389.43 7931.07,2389.43 7931.07,2389.45 7931.05,2389.45" customShape="1"/>
    <junction id="n24" type="dead_end" x="7825.69" y="2518.74" incLanes="" intLanes="" shape="7825.68,2518.73 7825.70,2518.73 7825.70,2518.75 7825.68,2518.75" customShape="1"/>
    <junction id="n25" type="priority" x="7817.65" y="2451.65" incLanes="197_0" intLanes=":n25_0_0" shape="7817.64,2451.64 7817.66,2451.64 7817.66,2451.66 7817.64,2451.66" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n26" type="dead_end" x="7822.28" y="2519.15" incLanes="" intLanes="" shape="7822.28,2519.14 7822.30,2519.14 7822.30,2519.16 7822.28,2519.16" customShape="1"/>
    <junction id="n27" type="priority" x="7814.25" y="2452.05" incLanes="198_0" intLanes=":n27_0_0 :n27_1_0" shape="7814.24,2452.04 7814.26,2452.04 7814.26,2452.06 7814.24,2452.06" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n28" type="priority" x="7821.06" y="2451.24" incLanes="210_0" intLanes=":n28_0_0" shape="7821.05,2451.23 7821.07,2451.23 7821.07,2451.25 7821.05,2451.25" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n29" type="dead_end" x="7829.10" y="2518.33" incLanes="199_0" intLanes="" shape="7829.09,2518.32 7829.11,2518.32 7829.11,2518.34 7829.09,2518.34" customShape="1"/>
    <junction id="n3" type="priority" x="7771.61" y="2403.78" incLanes="186_0" intLanes=":n3_0_0 :n3_1_0" shape="7771.60,2403.77 7771.62,2403.77 7771.62,2403.79 7771.60,2403.79" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="7824.47" y="2450.83" incLanes="225_0 213_0" intLanes=":n30_0_0 :n30_1_0" shape="7824.46,2450.82 7824.48,2450.82 7824.48,2450.84 7824.46,2450.84" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n31" type="dead_end" x="7832.50" y="2517.92" incLanes="200_0" intLanes="" shape="7832.50,2517.91 7832.52,2517.91 7832.52,2517.93 7832.50,2517.93" customShape="1"/>
    <junction id="n4" type="priority" x="7771.54" y="2410.64" incLanes="219_0" intLanes=":n4_0_0" shape="7771.53,2410.63 7771.55,2410.63 7771.55,2410.65 7771.53,2410.65" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n5" type="dead_end" x="7703.20" y="2409.98" incLanes="187_0" intLanes="" shape="7703.19,2409.97 7703.21,2409.97 7703.21,2409.99 7703.19,2409.99" customShape="1"/>
    <junction id="n6" type="priority" x="7771.51" y="2414.08" incLanes="234_0 222_0" intLanes=":n6_0_0 :n6_1_0" shape="7771.50,2414.07 7771.52,2414.07 7771.52,2414.09 7771.50,2414.09" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n7" type="dead_end" x="7703.17" y="2413.42" incLanes="188_0" intLanes="" shape="7703.16,2413.40 7703.18,2413.40 7703.18,2413.42 7703.16,2413.42" customShape="1"/>
    <junction id="n8" type="dead_end" x="7812.15" y="2299.26" incLanes="" intLanes="" shape="7812.14,2299.25 7812.16,2299.25 7812.16,2299.27 7812.14,2299.27" customShape="1"/>
    <junction id="n9" type="priority" x="7814.51" y="2366.22" incLanes="189_0" intLanes=":n9_0_0" shape="7814.50,2366.21 7814.52,2366.21 7814.52,2366.23 7814.50,2366.23" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="185" to="201" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="186" to="207" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="186" to="204" fromLane="0" toLane="0" via=":n3_1_0" dir="s" state="M"/>
    <connection from="189" to="210" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="190" to="216" fromLane="0" toLane="0" via=":n11_0_0" dir="s" state="M"/>
    <connection from="190" to="213" fromLane="0" toLane="0" via=":n11_1_0" dir="s" state="M"/>
    <connection from="193" to="219" fromLane="0" toLane="0" via=":n17_0_0" dir="s" state="M"/>
    <connection from="194" to="225" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="194" to="222" fromLane="0" toLane="0" via=":n19_1_0" dir="s" state="M"/>
    <connection from="197" to="228" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="198" to="234" fromLane="0" toLane="0" via=":n27_0_0" dir="s" state="M"/>
    <connection from="198" to="231" fromLane="0" toLane="0" via=":n27_1_0" dir="s" state="M"/>
    <connection from="201" to="195" fromLane="0" toLane="0" via=":n20_0_0" dir="s" state="M"/>
    <connection from="204" to="196" fromLane="0" toLane="0" via=":n22_1_0" dir="s" state="M"/>
    <connection from="207" to="192" fromLane="0" toLane="0" via=":n14_0_0" dir="s" state="m"/>
    <connection from="210" to="199" fromLane="0" toLane="0" via=":n28_0_0" dir="s" state="M"/>
    <connection from="213" to="200" fromLane="0" toLane="0" via=":n30_1_0" dir="s" state="M"/>
    <connection from="216" to="196" fromLane="0" toLane="0" via=":n22_0_0" dir="s" state="m"/>
    <connection from="219" to="187" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="222" to="188" fromLane="0" toLane="0" via=":n6_1_0" dir="s" state="M"/>
    <connection from="225" to="200" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="m"/>
    <connection from="228" to="191" fromLane="0" toLane="0" via=":n12_0_0" dir="s" state="M"/>
    <connection from="231" to="192" fromLane="0" toLane="0" via=":n14_1_0" dir="s" state="M"/>
    <connection from="234" to="188" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="m"/>

    <connection from=":n1_0" to="201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_0" to="216" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_1" to="213" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_0" to="191" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_0" to="192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_1" to="192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_0" to="219" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_0" to="225" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_1" to="222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_0" to="195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_0" to="196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_1" to="196" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_0" to="228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n27_0" to="234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n27_1" to="231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n28_0" to="199" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="207" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1" to="204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_0" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_1" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_0" to="210" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
