<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-5517.31,5117.87,-5320.00,5317.03" origBoundary="-5517.32,5117.86,-5319.99,5317.05" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5441.84,5179.37 -5441.84,5179.37"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5376.52,5186.19 -5376.52,5186.19"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5376.52,5186.19 -5376.52,5186.19"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5389.84,5255.43 -5389.84,5255.43"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5392.92,5257.65 -5392.92,5257.65"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5392.92,5257.65 -5392.92,5257.65"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5386.75,5253.21 -5386.75,5253.21"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5383.67,5250.99 -5383.67,5250.99"/>
    </edge>
    <edge id=":n18_1" function="internal">
        <lane id=":n18_1_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5383.67,5250.99 -5383.67,5250.99"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5458.46,5241.93 -5458.46,5241.93"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5458.46,5241.93 -5458.46,5241.93"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5456.47,5245.16 -5456.47,5245.16"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5456.47,5245.16 -5456.47,5245.16"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5438.84,5177.05 -5438.84,5177.05"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5438.84,5177.05 -5438.84,5177.05"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5444.85,5181.69 -5444.85,5181.69"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5447.86,5184.01 -5447.86,5184.01"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5447.86,5184.01 -5447.86,5184.01"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5374.24,5189.23 -5374.24,5189.23"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5374.24,5189.23 -5374.24,5189.23"/>
    </edge>

    <edge id="180" from="n0" to="n1" priority="2" spreadType="center">
        <lane id="180_0" index="0" disallow="pedestrian" speed="22.35" length="74.74" width="3.80" shape="-5487.49,5120.19 -5441.84,5179.37"/>
        <param key="womd_lane_id" value="180"/>
    </edge>
    <edge id="181" from="n2" to="n3" priority="2" spreadType="center">
        <lane id="181_0" index="0" disallow="pedestrian" speed="22.35" length="74.73" width="3.80" shape="-5484.48,5117.87 -5438.84,5177.05"/>
        <param key="womd_lane_id" value="181"/>
    </edge>
    <edge id="182" from="n4" to="n5" priority="2" spreadType="center">
        <lane id="182_0" index="0" disallow="pedestrian" speed="22.35" length="74.74" width="3.80" shape="-5444.85,5181.69 -5490.50,5122.51"/>
        <param key="womd_lane_id" value="182"/>
    </edge>
    <edge id="183" from="n6" to="n7" priority="2" spreadType="center">
        <lane id="183_0" index="0" disallow="pedestrian" speed="22.35" length="74.73" width="3.80" shape="-5447.86,5184.01 -5493.50,5124.83"/>
        <param key="womd_lane_id" value="183"/>
    </edge>
    <edge id="184" from="n8" to="n9" priority="2" spreadType="center">
        <lane id="184_0" index="0" disallow="pedestrian" speed="15.65" length="67.79" width="3.80" shape="-5320.00,5148.57 -5374.24,5189.23"/>
        <param key="womd_lane_id" value="184"/>
    </edge>
    <edge id="185" from="n10" to="n11" priority="2" spreadType="center">
        <lane id="185_0" index="0" disallow="pedestrian" speed="15.65" length="67.79" width="3.80" shape="-5376.52,5186.19 -5322.28,5145.53"/>
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n12" to="n13" priority="2" spreadType="center">
        <lane id="186_0" index="0" disallow="pedestrian" speed="22.35" length="73.21" width="3.80" shape="-5347.02,5314.81 -5389.84,5255.43"/>
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n14" to="n15" priority="2" spreadType="center">
        <lane id="187_0" index="0" disallow="pedestrian" speed="22.35" length="73.22" width="3.80" shape="-5350.10,5317.04 -5392.92,5257.65"/>
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n16" to="n17" priority="2" spreadType="center">
        <lane id="188_0" index="0" disallow="pedestrian" speed="22.35" length="73.20" width="3.80" shape="-5386.75,5253.21 -5343.94,5312.59"/>
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n18" to="n19" priority="2" spreadType="center">
        <lane id="189_0" index="0" disallow="pedestrian" speed="22.35" length="73.20" width="3.80" shape="-5383.67,5250.99 -5340.86,5310.37"/>
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n20" to="n21" priority="2" spreadType="center">
        <lane id="190_0" index="0" disallow="pedestrian" speed="15.65" length="69.10" width="3.80" shape="-5517.31,5278.15 -5458.46,5241.93"/>
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n22" to="n23" priority="2" spreadType="center">
        <lane id="191_0" index="0" disallow="pedestrian" speed="15.65" length="69.10" width="3.80" shape="-5456.47,5245.16 -5515.32,5281.38"/>
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n1" to="n16" priority="2" spreadType="center" shape="-5441.84,5179.37 -5434.87,5188.46 -5427.93,5197.57 -5420.72,5207.10 -5413.86,5216.27 -5407.02,5225.46 -5400.23,5234.68 -5393.47,5243.93 -5386.75,5253.21">
        <lane id="192_0" index="0" disallow="pedestrian" speed="22.35" length="92.13" width="3.80" shape="-5441.84,5179.37 -5434.87,5188.46 -5427.93,5197.57 -5420.72,5207.10 -5413.86,5216.27 -5407.02,5225.46 -5400.23,5234.68 -5393.47,5243.93 -5386.75,5253.21"/>
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="195" from="n3" to="n18" priority="2" spreadType="center" shape="-5438.84,5177.05 -5431.85,5186.15 -5424.90,5195.27 -5417.69,5204.82 -5410.81,5214.00 -5403.97,5223.20 -5397.17,5232.44 -5390.40,5241.70 -5383.67,5250.99">
        <lane id="195_0" index="0" disallow="pedestrian" speed="22.35" length="92.26" width="3.80" shape="-5438.84,5177.05 -5431.85,5186.15 -5424.90,5195.27 -5417.69,5204.82 -5410.81,5214.00 -5403.97,5223.20 -5397.17,5232.44 -5390.40,5241.70 -5383.67,5250.99"/>
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="198" from="n3" to="n10" priority="2" spreadType="center" shape="-5438.84,5177.05 -5436.69,5179.78 -5434.80,5182.09 -5432.85,5184.35 -5430.85,5186.55 -5428.77,5188.69 -5426.98,5190.41 -5425.12,5192.05 -5423.58,5193.30 -5421.98,5194.49 -5420.34,5195.60 -5418.63,5196.61 -5416.86,5197.51 -5415.03,5198.29 -5413.15,5198.93 -5412.19,5199.19 -5411.22,5199.40 -5409.75,5199.66 -5408.27,5199.81 -5407.28,5199.86 -5406.28,5199.86 -5404.80,5199.80 -5402.82,5199.58 -5400.87,5199.21 -5398.94,5198.72 -5397.05,5198.12 -5395.19,5197.42 -5393.36,5196.65 -5391.12,5195.58 -5388.93,5194.41 -5386.35,5192.92 -5384.25,5191.60 -5381.76,5189.95 -5379.32,5188.25 -5376.52,5186.19">
        <lane id="198_0" index="0" disallow="pedestrian" speed="11.18" length="74.50" width="3.80" shape="-5438.84,5177.05 -5436.69,5179.78 -5434.80,5182.09 -5432.85,5184.35 -5430.85,5186.55 -5428.77,5188.69 -5426.98,5190.41 -5425.12,5192.05 -5423.58,5193.30 -5421.98,5194.49 -5420.34,5195.60 -5418.63,5196.61 -5416.86,5197.51 -5415.03,5198.29 -5413.15,5198.93 -5412.19,5199.19 -5411.22,5199.40 -5409.75,5199.66 -5408.27,5199.81 -5407.28,5199.86 -5406.28,5199.86 -5404.80,5199.80 -5402.82,5199.58 -5400.87,5199.21 -5398.94,5198.72 -5397.05,5198.12 -5395.19,5197.42 -5393.36,5196.65 -5391.12,5195.58 -5388.93,5194.41 -5386.35,5192.92 -5384.25,5191.60 -5381.76,5189.95 -5379.32,5188.25 -5376.52,5186.19"/>
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="201" from="n9" to="n22" priority="2" spreadType="center" shape="-5374.24,5189.23 -5383.88,5196.37 -5394.01,5203.70 -5404.22,5210.90 -5414.51,5217.99 -5424.89,5224.96 -5435.34,5231.81 -5445.87,5238.55 -5456.47,5245.16">
        <lane id="201_0" index="0" disallow="pedestrian" speed="15.65" length="99.48" width="3.80" shape="-5374.24,5189.23 -5383.88,5196.37 -5394.01,5203.70 -5404.22,5210.90 -5414.51,5217.99 -5424.89,5224.96 -5435.34,5231.81 -5445.87,5238.55 -5456.47,5245.16"/>
        <param key="womd_lane_id" value="201"/>
    </edge>
    <edge id="204" from="n9" to="n18" priority="2" spreadType="center" shape="-5374.24,5189.23 -5377.01,5191.35 -5379.34,5193.22 -5381.63,5195.15 -5383.86,5197.14 -5385.67,5198.86 -5387.41,5200.64 -5389.08,5202.49 -5390.36,5204.03 -5391.56,5205.62 -5392.68,5207.27 -5393.70,5208.98 -5394.61,5210.76 -5395.39,5212.59 -5395.88,5214.01 -5396.16,5214.96 -5396.39,5215.93 -5396.67,5217.40 -5396.84,5218.89 -5396.91,5219.88 -5396.93,5220.88 -5396.89,5222.38 -5396.69,5224.36 -5396.36,5226.33 -5395.89,5228.27 -5395.31,5230.18 -5394.64,5232.05 -5393.89,5233.90 -5392.84,5236.16 -5391.71,5238.38 -5390.50,5240.56 -5388.96,5243.13 -5387.36,5245.65 -5385.68,5248.13 -5383.67,5250.99">
        <lane id="204_0" index="0" disallow="pedestrian" speed="11.18" length="73.80" width="3.80" shape="-5374.24,5189.23 -5377.01,5191.35 -5379.34,5193.22 -5381.63,5195.15 -5383.86,5197.14 -5385.67,5198.86 -5387.41,5200.64 -5389.08,5202.49 -5390.36,5204.03 -5391.56,5205.62 -5392.68,5207.27 -5393.70,5208.98 -5394.61,5210.76 -5395.39,5212.59 -5395.88,5214.01 -5396.16,5214.96 -5396.39,5215.93 -5396.67,5217.40 -5396.84,5218.89 -5396.91,5219.88 -5396.93,5220.88 -5396.89,5222.38 -5396.69,5224.36 -5396.36,5226.33 -5395.89,5228.27 -5395.31,5230.18 -5394.64,5232.05 -5393.89,5233.90 -5392.84,5236.16 -5391.71,5238.38 -5390.50,5240.56 -5388.96,5243.13 -5387.36,5245.65 -5385.68,5248.13 -5383.67,5250.99"/>
        <param key="womd_lane_id" value="204"/>
    </edge>
    <edge id="207" from="n13" to="n4" priority="2" spreadType="center" shape="-5389.84,5255.43 -5396.55,5246.17 -5403.29,5236.93 -5410.08,5227.72 -5416.90,5218.54 -5423.76,5209.39 -5430.95,5199.86 -5437.89,5190.76 -5444.85,5181.69">
        <lane id="207_0" index="0" disallow="pedestrian" speed="22.35" length="92.00" width="3.80" shape="-5389.84,5255.43 -5396.55,5246.17 -5403.29,5236.93 -5410.08,5227.72 -5416.90,5218.54 -5423.76,5209.39 -5430.95,5199.86 -5437.89,5190.76 -5444.85,5181.69"/>
        <param key="womd_lane_id" value="207"/>
    </edge>
    <edge id="210" from="n15" to="n6" priority="2" spreadType="center" shape="-5392.92,5257.65 -5399.66,5248.35 -5406.43,5239.08 -5413.24,5229.83 -5420.10,5220.61 -5426.98,5211.42 -5433.91,5202.26 -5440.87,5193.12 -5447.86,5184.01">
        <lane id="210_0" index="0" disallow="pedestrian" speed="22.35" length="91.88" width="3.80" shape="-5392.92,5257.65 -5399.66,5248.35 -5406.43,5239.08 -5413.24,5229.83 -5420.10,5220.61 -5426.98,5211.42 -5433.91,5202.26 -5440.87,5193.12 -5447.86,5184.01"/>
        <param key="womd_lane_id" value="210"/>
    </edge>
    <edge id="213" from="n15" to="n22" priority="2" spreadType="center" shape="-5392.92,5257.65 -5394.99,5254.84 -5396.82,5252.46 -5398.71,5250.13 -5400.33,5248.23 -5402.34,5246.00 -5404.09,5244.21 -5405.90,5242.49 -5407.41,5241.18 -5408.97,5239.92 -5410.58,5238.75 -5412.26,5237.66 -5414.00,5236.67 -5415.80,5235.80 -5417.66,5235.07 -5419.57,5234.47 -5421.03,5234.13 -5422.50,5233.88 -5424.49,5233.68 -5426.49,5233.63 -5428.49,5233.73 -5430.47,5233.96 -5432.44,5234.31 -5434.39,5234.77 -5436.31,5235.32 -5438.21,5235.94 -5440.55,5236.83 -5442.85,5237.80 -5445.56,5239.07 -5448.24,5240.43 -5450.87,5241.86 -5453.47,5243.36 -5456.47,5245.16">
        <lane id="213_0" index="0" disallow="pedestrian" speed="11.18" length="75.47" width="3.80" shape="-5392.92,5257.65 -5394.99,5254.84 -5396.82,5252.46 -5398.71,5250.13 -5400.33,5248.23 -5402.34,5246.00 -5404.09,5244.21 -5405.90,5242.49 -5407.41,5241.18 -5408.97,5239.92 -5410.58,5238.75 -5412.26,5237.66 -5414.00,5236.67 -5415.80,5235.80 -5417.66,5235.07 -5419.57,5234.47 -5421.03,5234.13 -5422.50,5233.88 -5424.49,5233.68 -5426.49,5233.63 -5428.49,5233.73 -5430.47,5233.96 -5432.44,5234.31 -5434.39,5234.77 -5436.31,5235.32 -5438.21,5235.94 -5440.55,5236.83 -5442.85,5237.80 -5445.56,5239.07 -5448.24,5240.43 -5450.87,5241.86 -5453.47,5243.36 -5456.47,5245.16"/>
        <param key="womd_lane_id" value="213"/>
    </edge>
    <edge id="216" from="n21" to="n10" priority="2" spreadType="center" shape="-5458.46,5241.93 -5447.90,5235.34 -5437.40,5228.63 -5426.99,5221.80 -5416.65,5214.85 -5406.39,5207.78 -5396.22,5200.60 -5386.12,5193.31 -5376.52,5186.19">
        <lane id="216_0" index="0" disallow="pedestrian" speed="15.65" length="99.14" width="3.80" shape="-5458.46,5241.93 -5447.90,5235.34 -5437.40,5228.63 -5426.99,5221.80 -5416.65,5214.85 -5406.39,5207.78 -5396.22,5200.60 -5386.12,5193.31 -5376.52,5186.19"/>
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="219" from="n21" to="n6" priority="2" spreadType="center" shape="-5458.46,5241.93 -5455.51,5240.06 -5453.02,5238.41 -5450.57,5236.68 -5448.57,5235.19 -5446.62,5233.64 -5444.72,5232.01 -5442.90,5230.31 -5441.51,5228.88 -5440.19,5227.38 -5438.95,5225.81 -5437.82,5224.17 -5437.05,5222.89 -5436.58,5222.00 -5436.15,5221.10 -5435.59,5219.72 -5435.26,5218.78 -5434.98,5217.82 -5434.66,5216.36 -5434.45,5214.88 -5434.36,5213.88 -5434.33,5212.88 -5434.38,5211.39 -5434.46,5210.39 -5434.58,5209.40 -5434.85,5207.93 -5435.32,5205.99 -5435.92,5204.09 -5436.63,5202.22 -5437.42,5200.39 -5438.52,5198.15 -5439.72,5195.96 -5440.99,5193.81 -5442.33,5191.71 -5444.02,5189.23 -5445.76,5186.80 -5447.86,5184.01">
        <lane id="219_0" index="0" disallow="pedestrian" speed="11.18" length="71.85" width="3.80" shape="-5458.46,5241.93 -5455.51,5240.06 -5453.02,5238.41 -5450.57,5236.68 -5448.57,5235.19 -5446.62,5233.64 -5444.72,5232.01 -5442.90,5230.31 -5441.51,5228.88 -5440.19,5227.38 -5438.95,5225.81 -5437.82,5224.17 -5437.05,5222.89 -5436.58,5222.00 -5436.15,5221.10 -5435.59,5219.72 -5435.26,5218.78 -5434.98,5217.82 -5434.66,5216.36 -5434.45,5214.88 -5434.36,5213.88 -5434.33,5212.88 -5434.38,5211.39 -5434.46,5210.39 -5434.58,5209.40 -5434.85,5207.93 -5435.32,5205.99 -5435.92,5204.09 -5436.63,5202.22 -5437.42,5200.39 -5438.52,5198.15 -5439.72,5195.96 -5440.99,5193.81 -5442.33,5191.71 -5444.02,5189.23 -5445.76,5186.80 -5447.86,5184.01"/>
        <param key="womd_lane_id" value="219"/>
    </edge>

    <junction id="n0" type="dead_end" x="-5487.49" y="5120.19" incLanes="" intLanes="" shape="-5487.50,5120.18 -5487.48,5120.18 -5487.48,5120.20 -5487.50,5120.20" customShape="1"/>
    <junction id="n1" type="priority" x="-5441.84" y="5179.37" incLanes="180_0" intLanes=":n1_0_0" shape="-5441.86,5179.36 -5441.84,5179.36 -5441.84,5179.38 -5441.86,5179.38" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="-5376.52" y="5186.19" incLanes="198_0 216_0" intLanes=":n10_0_0 :n10_1_0" shape="-5376.52,5186.18 -5376.50,5186.18 -5376.50,5186.20 -5376.52,5186.20" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n11" type="dead_end" x="-5322.28" y="5145.53" incLanes="185_0" intLanes="" shape="-5322.29,5145.52 -5322.27,5145.52 -5322.27,5145.54 -5322.29,5145.54" customShape="1"/>
    <junction id="n12" type="dead_end" x="-5347.02" y="5314.81" incLanes="" intLanes="" shape="-5347.03,5314.80 -5347.01,5314.80 -5347.01,5314.82 -5347.03,5314.82" customShape="1"/>
    <junction id="n13" type="priority" x="-5389.84" y="5255.43" incLanes="186_0" intLanes=":n13_0_0" shape="-5389.85,5255.42 -5389.83,5255.42 -5389.83,5255.44 -5389.85,5255.44" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n14" type="dead_end" x="-5350.10" y="5317.04" incLanes="" intLanes="" shape="-5350.11,5317.02 -5350.09,5317.02 -5350.09,5317.04 -5350.11,5317.04" customShape="1"/>
    <junction id="n15" type="priority" x="-5392.92" y="5257.65" incLanes="187_0" intLanes=":n15_0_0 :n15_1_0" shape="-5392.93,5257.64 -5392.91,5257.64 -5392.91,5257.66 -5392.93,5257.66" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n16" type="priority" x="-5386.75" y="5253.21" incLanes="192_0" intLanes=":n16_0_0" shape="-5386.76,5253.20 -5386.74,5253.20 -5386.74,5253.22 -5386.76,5253.22" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n17" type="dead_end" x="-5343.94" y="5312.59" incLanes="188_0" intLanes="" shape="-5343.95,5312.58 -5343.93,5312.58 -5343.93,5312.60 -5343.95,5312.60" customShape="1"/>
    <junction id="n18" type="priority" x="-5383.67" y="5250.99" incLanes="204_0 195_0" intLanes=":n18_0_0 :n18_1_0" shape="-5383.68,5250.98 -5383.66,5250.98 -5383.66,5251.00 -5383.68,5251.00" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n19" type="dead_end" x="-5340.86" y="5310.37" incLanes="189_0" intLanes="" shape="-5340.87,5310.36 -5340.85,5310.36 -5340.85,5310.38 -5340.87,5310.38" customShape="1"/>
    <junction id="n2" type="dead_end" x="-5484.48" y="5117.87" incLanes="" intLanes="" shape="-5484.49,5117.86 -5484.47,5117.86 -5484.47,5117.88 -5484.49,5117.88" customShape="1"/>
    <junction id="n20" type="dead_end" x="-5517.31" y="5278.15" incLanes="" intLanes="" shape="-5517.32,5278.14 -5517.30,5278.14 -5517.30,5278.16 -5517.32,5278.16" customShape="1"/>
    <junction id="n21" type="priority" x="-5458.46" y="5241.93" incLanes="190_0" intLanes=":n21_0_0 :n21_1_0" shape="-5458.47,5241.92 -5458.45,5241.92 -5458.45,5241.94 -5458.47,5241.94" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n22" type="priority" x="-5456.47" y="5245.16" incLanes="213_0 201_0" intLanes=":n22_0_0 :n22_1_0" shape="-5456.48,5245.15 -5456.46,5245.15 -5456.46,5245.17 -5456.48,5245.17" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n23" type="dead_end" x="-5515.32" y="5281.38" incLanes="191_0" intLanes="" shape="-5515.33,5281.37 -5515.31,5281.37 -5515.31,5281.39 -5515.33,5281.39" customShape="1"/>
    <junction id="n3" type="priority" x="-5438.84" y="5177.05" incLanes="181_0" intLanes=":n3_0_0 :n3_1_0" shape="-5438.85,5177.04 -5438.83,5177.04 -5438.83,5177.06 -5438.85,5177.06" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="-5444.85" y="5181.69" incLanes="207_0" intLanes=":n4_0_0" shape="-5444.86,5181.68 -5444.84,5181.68 -5444.84,5181.70 -5444.86,5181.70" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n5" type="dead_end" x="-5490.50" y="5122.51" incLanes="182_0" intLanes="" shape="-5490.51,5122.50 -5490.49,5122.50 -5490.49,5122.52 -5490.51,5122.52" customShape="1"/>
    <junction id="n6" type="priority" x="-5447.86" y="5184.01" incLanes="219_0 210_0" intLanes=":n6_0_0 :n6_1_0" shape="-5447.87,5184.00 -5447.85,5184.00 -5447.85,5184.02 -5447.87,5184.02" customShape="1">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n7" type="dead_end" x="-5493.50" y="5124.83" incLanes="183_0" intLanes="" shape="-5493.52,5124.82 -5493.50,5124.82 -5493.50,5124.84 -5493.52,5124.84" customShape="1"/>
    <junction id="n8" type="dead_end" x="-5320.00" y="5148.57" incLanes="" intLanes="" shape="-5320.01,5148.56 -5319.99,5148.56 -5319.99,5148.58 -5320.01,5148.58" customShape="1"/>
    <junction id="n9" type="priority" x="-5374.24" y="5189.23" incLanes="184_0" intLanes=":n9_0_0 :n9_1_0" shape="-5374.25,5189.22 -5374.23,5189.22 -5374.23,5189.24 -5374.25,5189.24" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="180" to="192" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="181" to="198" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="181" to="195" fromLane="0" toLane="0" via=":n3_1_0" dir="s" state="M"/>
    <connection from="184" to="204" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="184" to="201" fromLane="0" toLane="0" via=":n9_1_0" dir="s" state="M"/>
    <connection from="186" to="207" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="187" to="213" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="187" to="210" fromLane="0" toLane="0" via=":n15_1_0" dir="s" state="M"/>
    <connection from="190" to="219" fromLane="0" toLane="0" via=":n21_0_0" dir="s" state="M"/>
    <connection from="190" to="216" fromLane="0" toLane="0" via=":n21_1_0" dir="s" state="M"/>
    <connection from="192" to="188" fromLane="0" toLane="0" via=":n16_0_0" dir="s" state="M"/>
    <connection from="195" to="189" fromLane="0" toLane="0" via=":n18_1_0" dir="s" state="M"/>
    <connection from="198" to="185" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="m"/>
    <connection from="201" to="191" fromLane="0" toLane="0" via=":n22_1_0" dir="s" state="M"/>
    <connection from="204" to="189" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="m"/>
    <connection from="207" to="182" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="210" to="183" fromLane="0" toLane="0" via=":n6_1_0" dir="s" state="M"/>
    <connection from="213" to="191" fromLane="0" toLane="0" via=":n22_0_0" dir="s" state="m"/>
    <connection from="216" to="185" fromLane="0" toLane="0" via=":n10_1_0" dir="s" state="M"/>
    <connection from="219" to="183" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="m"/>

    <connection from=":n1_0" to="192" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_0" to="185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_1" to="185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_0" to="207" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_0" to="213" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_1" to="210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_0" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_0" to="189" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_1" to="189" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_0" to="219" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_1" to="216" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_0" to="191" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_1" to="191" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="198" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1" to="195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="182" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_0" to="204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_1" to="201" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
