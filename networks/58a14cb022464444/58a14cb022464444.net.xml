<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" junctionsEndpointShape="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-5522.90,5112.20,-5314.72,5322.28" origBoundary="-5522.91,5112.19,-5314.71,5322.29" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5444.42,5176.03 -5444.42,5176.03"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5453.45,5182.99 -5453.45,5182.99"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5371.24,5186.98 -5371.24,5186.98"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5368.96,5190.02 -5368.96,5190.02"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5373.52,5183.94 -5373.52,5183.94"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5375.80,5180.90 -5375.80,5180.90"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5387.66,5258.46 -5387.66,5258.46"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5390.74,5260.68 -5390.74,5260.68"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5393.82,5262.90 -5393.82,5262.90"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5384.57,5256.24 -5384.57,5256.24"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5381.49,5254.01 -5381.49,5254.01"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5441.41,5173.71 -5441.41,5173.71"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5378.41,5251.79 -5378.41,5251.79"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5462.06,5244.14 -5462.06,5244.14"/>
    </edge>
    <edge id=":n35_0" function="internal">
        <lane id=":n35_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5464.05,5240.90 -5464.05,5240.90"/>
    </edge>
    <edge id=":n36_0" function="internal">
        <lane id=":n36_0_0" index="0" disallow="pedestrian" speed="15.65" length="0.10" width="3.80" shape="-5460.07,5247.38 -5460.07,5247.38"/>
    </edge>
    <edge id=":n38_0" function="internal">
        <lane id=":n38_0_0" index="0" disallow="pedestrian" speed="13.41" length="0.10" width="3.80" shape="-5458.08,5250.61 -5458.08,5250.61"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" disallow="pedestrian" speed="16.77" length="0.10" width="3.80" shape="-5438.41,5171.39 -5438.41,5171.39"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5447.43,5178.35 -5447.43,5178.35"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" disallow="pedestrian" speed="22.35" length="0.10" width="3.80" shape="-5450.44,5180.67 -5450.44,5180.67"/>
    </edge>

    <edge id="180" from="n0" to="n1" priority="2" spreadType="center">
        <lane id="180_0" index="0" disallow="pedestrian" speed="22.35" length="74.75" width="3.80" shape="-5490.07,5116.84 -5444.42,5176.03"/>
        <param key="womd_lane_id" value="180"/>
    </edge>
    <edge id="181" from="n2" to="n3" priority="2" spreadType="center">
        <lane id="181_0" index="0" disallow="pedestrian" speed="22.35" length="74.75" width="3.80" shape="-5487.06,5114.52 -5441.41,5173.71"/>
        <param key="womd_lane_id" value="181"/>
    </edge>
    <edge id="182" from="n4" to="n5" priority="2" spreadType="center">
        <lane id="182_0" index="0" disallow="pedestrian" speed="22.35" length="74.74" width="3.80" shape="-5484.05,5112.20 -5438.41,5171.39"/>
        <param key="womd_lane_id" value="182"/>
    </edge>
    <edge id="183" from="n6" to="n7" priority="2" spreadType="center">
        <lane id="183_0" index="0" disallow="pedestrian" speed="22.35" length="74.74" width="3.80" shape="-5447.43,5178.35 -5493.08,5119.17"/>
        <param key="womd_lane_id" value="183"/>
    </edge>
    <edge id="184" from="n8" to="n9" priority="2" spreadType="center">
        <lane id="184_0" index="0" disallow="pedestrian" speed="22.35" length="74.73" width="3.80" shape="-5450.44,5180.67 -5496.08,5121.49"/>
        <param key="womd_lane_id" value="184"/>
    </edge>
    <edge id="185" from="n10" to="n11" priority="2" spreadType="center">
        <lane id="185_0" index="0" disallow="pedestrian" speed="22.35" length="74.73" width="3.80" shape="-5453.45,5182.99 -5499.09,5123.81"/>
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n12" to="n13" priority="2" spreadType="center">
        <lane id="186_0" index="0" disallow="pedestrian" speed="15.65" length="67.79" width="3.80" shape="-5317.00,5146.32 -5371.24,5186.98"/>
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n14" to="n15" priority="2" spreadType="center">
        <lane id="187_0" index="0" disallow="pedestrian" speed="15.65" length="67.79" width="3.80" shape="-5314.72,5149.36 -5368.96,5190.02"/>
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n16" to="n17" priority="2" spreadType="center">
        <lane id="188_0" index="0" disallow="pedestrian" speed="15.65" length="67.79" width="3.80" shape="-5373.52,5183.94 -5319.28,5143.28"/>
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n18" to="n19" priority="2" spreadType="center">
        <lane id="189_0" index="0" disallow="pedestrian" speed="15.65" length="67.79" width="3.80" shape="-5375.80,5180.90 -5321.56,5140.24"/>
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n20" to="n21" priority="2" spreadType="center">
        <lane id="190_0" index="0" disallow="pedestrian" speed="22.35" length="73.21" width="3.80" shape="-5344.84,5317.84 -5387.66,5258.46"/>
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n22" to="n23" priority="2" spreadType="center">
        <lane id="191_0" index="0" disallow="pedestrian" speed="22.35" length="73.21" width="3.80" shape="-5347.92,5320.06 -5390.74,5260.68"/>
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n24" to="n25" priority="2" spreadType="center">
        <lane id="192_0" index="0" disallow="pedestrian" speed="22.35" length="73.21" width="3.80" shape="-5351.00,5322.28 -5393.82,5262.90"/>
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n26" to="n27" priority="2" spreadType="center">
        <lane id="193_0" index="0" disallow="pedestrian" speed="22.35" length="73.20" width="3.80" shape="-5384.57,5256.24 -5341.76,5315.62"/>
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="n28" to="n29" priority="2" spreadType="center">
        <lane id="194_0" index="0" disallow="pedestrian" speed="22.35" length="73.20" width="3.80" shape="-5381.49,5254.01 -5338.68,5313.39"/>
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="n30" to="n31" priority="2" spreadType="center">
        <lane id="195_0" index="0" disallow="pedestrian" speed="22.35" length="73.21" width="3.80" shape="-5378.41,5251.79 -5335.59,5311.17"/>
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="196" from="n32" to="n33" priority="2" spreadType="center">
        <lane id="196_0" index="0" disallow="pedestrian" speed="15.65" length="69.10" width="3.80" shape="-5520.91,5280.36 -5462.06,5244.14"/>
        <param key="womd_lane_id" value="196"/>
    </edge>
    <edge id="197" from="n34" to="n35" priority="2" spreadType="center">
        <lane id="197_0" index="0" disallow="pedestrian" speed="15.65" length="69.10" width="3.80" shape="-5522.90,5277.12 -5464.05,5240.90"/>
        <param key="womd_lane_id" value="197"/>
    </edge>
    <edge id="198" from="n36" to="n37" priority="2" spreadType="center">
        <lane id="198_0" index="0" disallow="pedestrian" speed="15.65" length="69.09" width="3.80" shape="-5460.07,5247.38 -5518.91,5283.60"/>
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="199" from="n38" to="n39" priority="2" spreadType="center">
        <lane id="199_0" index="0" disallow="pedestrian" speed="15.65" length="69.09" width="3.80" shape="-5458.08,5250.61 -5516.92,5286.83"/>
        <param key="womd_lane_id" value="199"/>
    </edge>
    <edge id="200" from="n1" to="n26" priority="2" spreadType="center" shape="-5444.42,5176.03 -5436.84,5185.90 -5429.30,5195.80 -5421.49,5206.13 -5414.03,5216.09 -5406.60,5226.08 -5399.22,5236.10 -5391.88,5246.15 -5384.57,5256.24">
        <lane id="200_0" index="0" disallow="pedestrian" speed="22.35" length="100.08" width="3.80" shape="-5444.42,5176.03 -5436.84,5185.90 -5429.30,5195.80 -5421.49,5206.13 -5414.03,5216.09 -5406.60,5226.08 -5399.22,5236.10 -5391.88,5246.15 -5384.57,5256.24"/>
        <param key="womd_lane_id" value="200"/>
    </edge>
    <edge id="203" from="n3" to="n28" priority="2" spreadType="center" shape="-5441.41,5173.71 -5433.82,5183.59 -5426.27,5193.50 -5418.46,5203.85 -5410.98,5213.82 -5403.55,5223.82 -5396.16,5233.86 -5388.80,5243.92 -5381.49,5254.01">
        <lane id="203_0" index="0" disallow="pedestrian" speed="22.35" length="100.20" width="3.80" shape="-5441.41,5173.71 -5433.82,5183.59 -5426.27,5193.50 -5418.46,5203.85 -5410.98,5213.82 -5403.55,5223.82 -5396.16,5233.86 -5388.80,5243.92 -5381.49,5254.01"/>
        <param key="womd_lane_id" value="203"/>
    </edge>
    <edge id="206" from="n5" to="n18" priority="2" spreadType="center" shape="-5438.41,5171.39 -5436.24,5174.13 -5434.35,5176.45 -5432.40,5178.73 -5430.38,5180.95 -5428.30,5183.10 -5426.50,5184.84 -5424.64,5186.50 -5423.10,5187.76 -5421.50,5188.97 -5419.85,5190.09 -5418.14,5191.12 -5416.37,5192.04 -5414.54,5192.84 -5412.66,5193.50 -5411.69,5193.77 -5410.72,5194.00 -5409.25,5194.27 -5407.76,5194.44 -5406.76,5194.50 -5405.76,5194.52 -5404.27,5194.47 -5402.28,5194.27 -5400.32,5193.92 -5398.38,5193.44 -5396.47,5192.85 -5394.59,5192.16 -5392.75,5191.38 -5390.50,5190.31 -5388.29,5189.15 -5385.69,5187.65 -5383.57,5186.34 -5381.07,5184.68 -5378.62,5182.97 -5375.80,5180.90">
        <lane id="206_0" index="0" disallow="pedestrian" speed="11.18" length="74.90" width="3.80" shape="-5438.41,5171.39 -5436.24,5174.13 -5434.35,5176.45 -5432.40,5178.73 -5430.38,5180.95 -5428.30,5183.10 -5426.50,5184.84 -5424.64,5186.50 -5423.10,5187.76 -5421.50,5188.97 -5419.85,5190.09 -5418.14,5191.12 -5416.37,5192.04 -5414.54,5192.84 -5412.66,5193.50 -5411.69,5193.77 -5410.72,5194.00 -5409.25,5194.27 -5407.76,5194.44 -5406.76,5194.50 -5405.76,5194.52 -5404.27,5194.47 -5402.28,5194.27 -5400.32,5193.92 -5398.38,5193.44 -5396.47,5192.85 -5394.59,5192.16 -5392.75,5191.38 -5390.50,5190.31 -5388.29,5189.15 -5385.69,5187.65 -5383.57,5186.34 -5381.07,5184.68 -5378.62,5182.97 -5375.80,5180.90"/>
        <param key="womd_lane_id" value="206"/>
    </edge>
    <edge id="209" from="n13" to="n36" priority="2" spreadType="center" shape="-5371.24,5186.98 -5381.68,5194.72 -5392.62,5202.62 -5403.64,5210.40 -5414.76,5218.05 -5425.96,5225.57 -5437.25,5232.97 -5448.62,5240.24 -5460.07,5247.38">
        <lane id="209_0" index="0" disallow="pedestrian" speed="15.65" length="107.46" width="3.80" shape="-5371.24,5186.98 -5381.68,5194.72 -5392.62,5202.62 -5403.64,5210.40 -5414.76,5218.05 -5425.96,5225.57 -5437.25,5232.97 -5448.62,5240.24 -5460.07,5247.38"/>
        <param key="womd_lane_id" value="209"/>
    </edge>
    <edge id="212" from="n15" to="n30" priority="2" spreadType="center" shape="-5368.96,5190.02 -5371.73,5192.15 -5374.07,5194.02 -5376.36,5195.94 -5378.59,5197.94 -5380.39,5199.66 -5382.14,5201.44 -5383.81,5203.29 -5385.08,5204.82 -5386.29,5206.42 -5387.41,5208.06 -5388.43,5209.78 -5389.34,5211.55 -5390.12,5213.39 -5390.61,5214.80 -5390.89,5215.76 -5391.12,5216.73 -5391.40,5218.20 -5391.58,5219.68 -5391.64,5220.68 -5391.67,5221.68 -5391.62,5223.17 -5391.43,5225.16 -5391.09,5227.12 -5390.63,5229.06 -5390.05,5230.97 -5389.38,5232.85 -5388.62,5234.70 -5387.58,5236.96 -5386.45,5239.18 -5385.24,5241.36 -5383.70,5243.93 -5382.09,5246.46 -5380.42,5248.94 -5378.41,5251.79">
        <lane id="212_0" index="0" disallow="pedestrian" speed="11.18" length="73.81" width="3.80" shape="-5368.96,5190.02 -5371.73,5192.15 -5374.07,5194.02 -5376.36,5195.94 -5378.59,5197.94 -5380.39,5199.66 -5382.14,5201.44 -5383.81,5203.29 -5385.08,5204.82 -5386.29,5206.42 -5387.41,5208.06 -5388.43,5209.78 -5389.34,5211.55 -5390.12,5213.39 -5390.61,5214.80 -5390.89,5215.76 -5391.12,5216.73 -5391.40,5218.20 -5391.58,5219.68 -5391.64,5220.68 -5391.67,5221.68 -5391.62,5223.17 -5391.43,5225.16 -5391.09,5227.12 -5390.63,5229.06 -5390.05,5230.97 -5389.38,5232.85 -5388.62,5234.70 -5387.58,5236.96 -5386.45,5239.18 -5385.24,5241.36 -5383.70,5243.93 -5382.09,5246.46 -5380.42,5248.94 -5378.41,5251.79"/>
        <param key="womd_lane_id" value="212"/>
    </edge>
    <edge id="215" from="n21" to="n6" priority="2" spreadType="center" shape="-5387.66,5258.46 -5394.69,5248.74 -5402.06,5238.65 -5409.47,5228.59 -5416.92,5218.56 -5424.42,5208.56 -5432.25,5198.20 -5439.82,5188.26 -5447.43,5178.35">
        <lane id="215_0" index="0" disallow="pedestrian" speed="22.35" length="99.95" width="3.80" shape="-5387.66,5258.46 -5394.69,5248.74 -5402.06,5238.65 -5409.47,5228.59 -5416.92,5218.56 -5424.42,5208.56 -5432.25,5198.20 -5439.82,5188.26 -5447.43,5178.35"/>
        <param key="womd_lane_id" value="215"/>
    </edge>
    <edge id="218" from="n23" to="n8" priority="2" spreadType="center" shape="-5390.74,5260.68 -5397.76,5250.98 -5405.12,5240.90 -5412.53,5230.85 -5419.97,5220.84 -5427.45,5210.85 -5435.28,5200.49 -5442.84,5190.56 -5450.44,5180.67">
        <lane id="218_0" index="0" disallow="pedestrian" speed="22.35" length="99.83" width="3.80" shape="-5390.74,5260.68 -5397.76,5250.98 -5405.12,5240.90 -5412.53,5230.85 -5419.97,5220.84 -5427.45,5210.85 -5435.28,5200.49 -5442.84,5190.56 -5450.44,5180.67"/>
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="221" from="n25" to="n38" priority="2" spreadType="center" shape="-5393.82,5262.90 -5395.89,5260.09 -5397.71,5257.72 -5399.59,5255.40 -5401.54,5253.13 -5403.56,5250.93 -5405.31,5249.16 -5407.13,5247.46 -5408.65,5246.16 -5410.21,5244.93 -5411.84,5243.77 -5413.52,5242.70 -5415.27,5241.74 -5417.07,5240.90 -5418.93,5240.19 -5420.84,5239.62 -5422.30,5239.29 -5423.78,5239.05 -5425.76,5238.87 -5427.76,5238.84 -5429.74,5238.95 -5431.72,5239.19 -5433.68,5239.55 -5435.62,5240.01 -5438.01,5240.71 -5439.90,5241.36 -5442.22,5242.26 -5444.51,5243.24 -5447.21,5244.52 -5449.87,5245.89 -5452.50,5247.32 -5455.09,5248.81 -5458.08,5250.61">
        <lane id="221_0" index="0" disallow="pedestrian" speed="11.18" length="76.24" width="3.80" shape="-5393.82,5262.90 -5395.89,5260.09 -5397.71,5257.72 -5399.59,5255.40 -5401.54,5253.13 -5403.56,5250.93 -5405.31,5249.16 -5407.13,5247.46 -5408.65,5246.16 -5410.21,5244.93 -5411.84,5243.77 -5413.52,5242.70 -5415.27,5241.74 -5417.07,5240.90 -5418.93,5240.19 -5420.84,5239.62 -5422.30,5239.29 -5423.78,5239.05 -5425.76,5238.87 -5427.76,5238.84 -5429.74,5238.95 -5431.72,5239.19 -5433.68,5239.55 -5435.62,5240.01 -5438.01,5240.71 -5439.90,5241.36 -5442.22,5242.26 -5444.51,5243.24 -5447.21,5244.52 -5449.87,5245.89 -5452.50,5247.32 -5455.09,5248.81 -5458.08,5250.61"/>
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="224" from="n33" to="n16" priority="2" spreadType="center" shape="-5462.06,5244.14 -5450.65,5237.02 -5439.31,5229.78 -5428.06,5222.41 -5416.90,5214.91 -5405.82,5207.28 -5394.83,5199.53 -5383.92,5191.65 -5373.52,5183.94">
        <lane id="224_0" index="0" disallow="pedestrian" speed="15.65" length="107.10" width="3.80" shape="-5462.06,5244.14 -5450.65,5237.02 -5439.31,5229.78 -5428.06,5222.41 -5416.90,5214.91 -5405.82,5207.28 -5394.83,5199.53 -5383.92,5191.65 -5373.52,5183.94"/>
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="227" from="n35" to="n10" priority="2" spreadType="center" shape="-5464.05,5240.90 -5461.10,5239.04 -5458.60,5237.38 -5456.15,5235.66 -5454.16,5234.17 -5452.20,5232.62 -5450.31,5230.99 -5448.49,5229.29 -5447.10,5227.85 -5445.78,5226.36 -5444.54,5224.79 -5443.41,5223.15 -5442.64,5221.86 -5442.17,5220.98 -5441.74,5220.08 -5441.17,5218.70 -5440.85,5217.75 -5440.57,5216.80 -5440.25,5215.33 -5440.03,5213.85 -5439.95,5212.86 -5439.92,5211.86 -5439.96,5210.36 -5440.05,5209.37 -5440.17,5208.38 -5440.44,5206.91 -5440.91,5204.97 -5441.51,5203.06 -5442.22,5201.20 -5443.01,5199.37 -5444.11,5197.13 -5445.30,5194.94 -5446.58,5192.79 -5447.92,5190.69 -5449.60,5188.21 -5451.35,5185.78 -5453.45,5182.99">
        <lane id="227_0" index="0" disallow="pedestrian" speed="11.18" length="71.85" width="3.80" shape="-5464.05,5240.90 -5461.10,5239.04 -5458.60,5237.38 -5456.15,5235.66 -5454.16,5234.17 -5452.20,5232.62 -5450.31,5230.99 -5448.49,5229.29 -5447.10,5227.85 -5445.78,5226.36 -5444.54,5224.79 -5443.41,5223.15 -5442.64,5221.86 -5442.17,5220.98 -5441.74,5220.08 -5441.17,5218.70 -5440.85,5217.75 -5440.57,5216.80 -5440.25,5215.33 -5440.03,5213.85 -5439.95,5212.86 -5439.92,5211.86 -5439.96,5210.36 -5440.05,5209.37 -5440.17,5208.38 -5440.44,5206.91 -5440.91,5204.97 -5441.51,5203.06 -5442.22,5201.20 -5443.01,5199.37 -5444.11,5197.13 -5445.30,5194.94 -5446.58,5192.79 -5447.92,5190.69 -5449.60,5188.21 -5451.35,5185.78 -5453.45,5182.99"/>
        <param key="womd_lane_id" value="227"/>
    </edge>

    <junction id="n0" type="dead_end" x="-5490.07" y="5116.84" incLanes="" intLanes="" shape="-5490.08,5116.84 -5490.06,5116.84 -5490.06,5116.85 -5490.08,5116.85" customShape="1"/>
    <junction id="n1" type="priority" x="-5444.42" y="5176.03" incLanes="180_0" intLanes=":n1_0_0" shape="-5444.43,5176.02 -5444.41,5176.02 -5444.41,5176.04 -5444.43,5176.04" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="-5453.45" y="5182.99" incLanes="227_0" intLanes=":n10_0_0" shape="-5453.46,5182.98 -5453.44,5182.98 -5453.44,5183.00 -5453.46,5183.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n11" type="dead_end" x="-5499.09" y="5123.81" incLanes="185_0" intLanes="" shape="-5499.10,5123.80 -5499.08,5123.80 -5499.08,5123.82 -5499.10,5123.82" customShape="1"/>
    <junction id="n12" type="dead_end" x="-5317.00" y="5146.32" incLanes="" intLanes="" shape="-5317.01,5146.31 -5316.99,5146.31 -5316.99,5146.34 -5317.01,5146.34" customShape="1"/>
    <junction id="n13" type="priority" x="-5371.24" y="5186.98" incLanes="186_0" intLanes=":n13_0_0" shape="-5371.25,5186.97 -5371.23,5186.97 -5371.23,5186.99 -5371.25,5186.99" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n14" type="dead_end" x="-5314.72" y="5149.36" incLanes="" intLanes="" shape="-5314.73,5149.35 -5314.71,5149.35 -5314.71,5149.38 -5314.73,5149.38" customShape="1"/>
    <junction id="n15" type="priority" x="-5368.96" y="5190.02" incLanes="187_0" intLanes=":n15_0_0" shape="-5368.97,5190.01 -5368.95,5190.01 -5368.95,5190.03 -5368.97,5190.03" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n16" type="priority" x="-5373.52" y="5183.94" incLanes="224_0" intLanes=":n16_0_0" shape="-5373.53,5183.93 -5373.51,5183.93 -5373.51,5183.95 -5373.53,5183.95" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n17" type="dead_end" x="-5319.28" y="5143.28" incLanes="188_0" intLanes="" shape="-5319.29,5143.27 -5319.27,5143.27 -5319.27,5143.30 -5319.29,5143.30" customShape="1"/>
    <junction id="n18" type="priority" x="-5375.80" y="5180.90" incLanes="206_0" intLanes=":n18_0_0" shape="-5375.80,5180.89 -5375.78,5180.89 -5375.78,5180.91 -5375.80,5180.91" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n19" type="dead_end" x="-5321.56" y="5140.24" incLanes="189_0" intLanes="" shape="-5321.57,5140.23 -5321.55,5140.23 -5321.55,5140.26 -5321.57,5140.26" customShape="1"/>
    <junction id="n2" type="dead_end" x="-5487.06" y="5114.52" incLanes="" intLanes="" shape="-5487.07,5114.51 -5487.05,5114.51 -5487.05,5114.54 -5487.07,5114.54" customShape="1"/>
    <junction id="n20" type="dead_end" x="-5344.84" y="5317.84" incLanes="" intLanes="" shape="-5344.85,5317.83 -5344.83,5317.83 -5344.83,5317.85 -5344.85,5317.85" customShape="1"/>
    <junction id="n21" type="priority" x="-5387.66" y="5258.46" incLanes="190_0" intLanes=":n21_0_0" shape="-5387.66,5258.45 -5387.64,5258.45 -5387.64,5258.47 -5387.66,5258.47" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n22" type="dead_end" x="-5347.92" y="5320.06" incLanes="" intLanes="" shape="-5347.93,5320.05 -5347.91,5320.05 -5347.91,5320.07 -5347.93,5320.07" customShape="1"/>
    <junction id="n23" type="priority" x="-5390.74" y="5260.68" incLanes="191_0" intLanes=":n23_0_0" shape="-5390.75,5260.67 -5390.73,5260.67 -5390.73,5260.69 -5390.75,5260.69" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n24" type="dead_end" x="-5351.00" y="5322.28" incLanes="" intLanes="" shape="-5351.01,5322.27 -5350.99,5322.27 -5350.99,5322.29 -5351.01,5322.29" customShape="1"/>
    <junction id="n25" type="priority" x="-5393.82" y="5262.90" incLanes="192_0" intLanes=":n25_0_0" shape="-5393.83,5262.89 -5393.81,5262.89 -5393.81,5262.91 -5393.83,5262.91" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n26" type="priority" x="-5384.57" y="5256.24" incLanes="200_0" intLanes=":n26_0_0" shape="-5384.58,5256.22 -5384.56,5256.22 -5384.56,5256.24 -5384.58,5256.24" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n27" type="dead_end" x="-5341.76" y="5315.62" incLanes="193_0" intLanes="" shape="-5341.77,5315.61 -5341.75,5315.61 -5341.75,5315.63 -5341.77,5315.63" customShape="1"/>
    <junction id="n28" type="priority" x="-5381.49" y="5254.01" incLanes="203_0" intLanes=":n28_0_0" shape="-5381.50,5254.00 -5381.48,5254.00 -5381.48,5254.02 -5381.50,5254.02" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n29" type="dead_end" x="-5338.68" y="5313.39" incLanes="194_0" intLanes="" shape="-5338.69,5313.38 -5338.67,5313.38 -5338.67,5313.40 -5338.69,5313.40" customShape="1"/>
    <junction id="n3" type="priority" x="-5441.41" y="5173.71" incLanes="181_0" intLanes=":n3_0_0" shape="-5441.42,5173.70 -5441.40,5173.70 -5441.40,5173.72 -5441.42,5173.72" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="-5378.41" y="5251.79" incLanes="212_0" intLanes=":n30_0_0" shape="-5378.42,5251.78 -5378.40,5251.78 -5378.40,5251.80 -5378.42,5251.80" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n31" type="dead_end" x="-5335.59" y="5311.17" incLanes="195_0" intLanes="" shape="-5335.60,5311.16 -5335.58,5311.16 -5335.58,5311.18 -5335.60,5311.18" customShape="1"/>
    <junction id="n32" type="dead_end" x="-5520.91" y="5280.36" incLanes="" intLanes="" shape="-5520.92,5280.35 -5520.90,5280.35 -5520.90,5280.37 -5520.92,5280.37" customShape="1"/>
    <junction id="n33" type="priority" x="-5462.06" y="5244.14" incLanes="196_0" intLanes=":n33_0_0" shape="-5462.07,5244.13 -5462.05,5244.13 -5462.05,5244.15 -5462.07,5244.15" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n34" type="dead_end" x="-5522.90" y="5277.12" incLanes="" intLanes="" shape="-5522.91,5277.11 -5522.89,5277.11 -5522.89,5277.13 -5522.91,5277.13" customShape="1"/>
    <junction id="n35" type="priority" x="-5464.05" y="5240.90" incLanes="197_0" intLanes=":n35_0_0" shape="-5464.06,5240.89 -5464.04,5240.89 -5464.04,5240.91 -5464.06,5240.91" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n36" type="priority" x="-5460.07" y="5247.38" incLanes="209_0" intLanes=":n36_0_0" shape="-5460.08,5247.37 -5460.06,5247.37 -5460.06,5247.39 -5460.08,5247.39" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n37" type="dead_end" x="-5518.91" y="5283.60" incLanes="198_0" intLanes="" shape="-5518.92,5283.59 -5518.90,5283.59 -5518.90,5283.61 -5518.92,5283.61" customShape="1"/>
    <junction id="n38" type="priority" x="-5458.08" y="5250.61" incLanes="221_0" intLanes=":n38_0_0" shape="-5458.09,5250.60 -5458.07,5250.60 -5458.07,5250.62 -5458.09,5250.62" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n39" type="dead_end" x="-5516.92" y="5286.83" incLanes="199_0" intLanes="" shape="-5516.93,5286.82 -5516.91,5286.82 -5516.91,5286.84 -5516.93,5286.84" customShape="1"/>
    <junction id="n4" type="dead_end" x="-5484.05" y="5112.20" incLanes="" intLanes="" shape="-5484.06,5112.20 -5484.04,5112.20 -5484.04,5112.22 -5484.06,5112.22" customShape="1"/>
    <junction id="n5" type="priority" x="-5438.41" y="5171.39" incLanes="182_0" intLanes=":n5_0_0" shape="-5438.42,5171.38 -5438.40,5171.38 -5438.40,5171.40 -5438.42,5171.40" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="-5447.43" y="5178.35" incLanes="215_0" intLanes=":n6_0_0" shape="-5447.44,5178.34 -5447.42,5178.34 -5447.42,5178.36 -5447.44,5178.36" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n7" type="dead_end" x="-5493.08" y="5119.17" incLanes="183_0" intLanes="" shape="-5493.08,5119.16 -5493.06,5119.16 -5493.06,5119.18 -5493.08,5119.18" customShape="1"/>
    <junction id="n8" type="priority" x="-5450.44" y="5180.67" incLanes="218_0" intLanes=":n8_0_0" shape="-5450.45,5180.66 -5450.43,5180.66 -5450.43,5180.68 -5450.45,5180.68" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n9" type="dead_end" x="-5496.08" y="5121.49" incLanes="184_0" intLanes="" shape="-5496.09,5121.48 -5496.07,5121.48 -5496.07,5121.50 -5496.09,5121.50" customShape="1"/>

    <connection from="180" to="200" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="181" to="203" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="182" to="206" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="186" to="209" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="187" to="212" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="190" to="215" fromLane="0" toLane="0" via=":n21_0_0" dir="s" state="M"/>
    <connection from="191" to="218" fromLane="0" toLane="0" via=":n23_0_0" dir="s" state="M"/>
    <connection from="192" to="221" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="196" to="224" fromLane="0" toLane="0" via=":n33_0_0" dir="s" state="M"/>
    <connection from="197" to="227" fromLane="0" toLane="0" via=":n35_0_0" dir="s" state="M"/>
    <connection from="200" to="193" fromLane="0" toLane="0" via=":n26_0_0" dir="s" state="M"/>
    <connection from="203" to="194" fromLane="0" toLane="0" via=":n28_0_0" dir="s" state="M"/>
    <connection from="206" to="189" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="209" to="198" fromLane="0" toLane="0" via=":n36_0_0" dir="s" state="M"/>
    <connection from="212" to="195" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="M"/>
    <connection from="215" to="183" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="218" to="184" fromLane="0" toLane="0" via=":n8_0_0" dir="s" state="M"/>
    <connection from="221" to="199" fromLane="0" toLane="0" via=":n38_0_0" dir="s" state="M"/>
    <connection from="224" to="188" fromLane="0" toLane="0" via=":n16_0_0" dir="s" state="M"/>
    <connection from="227" to="185" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>

    <connection from=":n1_0" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_0" to="185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_0" to="209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_0" to="212" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_0" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_0" to="189" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_0" to="215" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_0" to="218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_0" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_0" to="193" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n28_0" to="194" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="203" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_0" to="195" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_0" to="224" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_0" to="227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n36_0" to="198" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n38_0" to="199" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="206" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_0" to="184" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
