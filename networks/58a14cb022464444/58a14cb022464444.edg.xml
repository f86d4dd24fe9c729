<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="180" from="n0" to="n1" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5487.488,5120.188 -5441.845,5179.371">
        <param key="womd_lane_id" value="180"/>
    </edge>
    <edge id="181" from="n2" to="n3" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5484.479,5117.868 -5438.836,5177.05">
        <param key="womd_lane_id" value="181"/>
    </edge>
    <edge id="182" from="n4" to="n5" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5444.853,5181.691 -5490.496,5122.509">
        <param key="womd_lane_id" value="182"/>
    </edge>
    <edge id="183" from="n6" to="n7" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5447.862,5184.011 -5493.505,5124.829">
        <param key="womd_lane_id" value="183"/>
    </edge>
    <edge id="184" from="n8" to="n9" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5319.998,5148.573 -5374.236,5189.231">
        <param key="womd_lane_id" value="184"/>
    </edge>
    <edge id="185" from="n10" to="n11" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5376.515,5186.191 -5322.277,5145.533">
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n12" to="n13" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5347.021,5314.813 -5389.836,5255.432">
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n14" to="n15" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5350.103,5317.035 -5392.918,5257.654">
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n16" to="n17" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5386.754,5253.21 -5343.939,5312.591">
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n18" to="n19" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5383.672,5250.988 -5340.857,5310.369">
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n20" to="n21" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5517.311,5278.147 -5458.464,5241.927">
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n22" to="n23" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5456.472,5245.163 -5515.319,5281.383">
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n1" to="n16" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5441.845,5179.371 -5434.868,5188.455 -5427.927,5197.566 -5420.723,5207.103 -5413.856,5216.27 -5407.024,5225.464 -5400.23,5234.685 -5393.473,5243.933 -5386.754,5253.21">
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="195" from="n3" to="n18" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5438.836,5177.05 -5431.85,5186.146 -5424.9,5195.27 -5417.686,5204.819 -5410.81,5213.998 -5403.969,5223.205 -5397.166,5232.438 -5390.4,5241.699 -5383.672,5250.988">
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="198" from="n3" to="n10" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5438.836,5177.05 -5436.686,5179.782 -5434.795,5182.086 -5432.853,5184.346 -5430.849,5186.552 -5428.773,5188.69 -5426.98,5190.407 -5425.12,5192.052 -5423.578,5193.305 -5421.985,5194.491 -5420.335,5195.598 -5418.626,5196.611 -5416.857,5197.515 -5415.03,5198.292 -5413.148,5198.927 -5412.189,5199.187 -5411.22,5199.405 -5409.751,5199.655 -5408.269,5199.809 -5407.277,5199.858 -5406.284,5199.865 -5404.796,5199.8 -5402.822,5199.577 -5400.869,5199.213 -5398.944,5198.722 -5397.051,5198.122 -5395.19,5197.425 -5393.363,5196.647 -5391.123,5195.575 -5388.929,5194.411 -5386.352,5192.915 -5384.246,5191.6 -5381.761,5189.954 -5379.319,5188.246 -5376.515,5186.191">
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="201" from="n9" to="n22" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5374.236,5189.231 -5383.878,5196.373 -5394.006,5203.696 -5404.219,5210.901 -5414.512,5217.99 -5424.886,5224.962 -5435.338,5231.815 -5445.867,5238.55 -5456.472,5245.163">
        <param key="womd_lane_id" value="201"/>
    </edge>
    <edge id="204" from="n9" to="n18" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5374.236,5189.231 -5377.007,5191.354 -5379.342,5193.224 -5381.631,5195.151 -5383.863,5197.143 -5385.669,5198.862 -5387.414,5200.643 -5389.085,5202.493 -5390.356,5204.03 -5391.559,5205.621 -5392.679,5207.271 -5393.702,5208.983 -5394.612,5210.758 -5395.391,5212.593 -5395.88,5214.007 -5396.157,5214.965 -5396.393,5215.934 -5396.667,5217.404 -5396.845,5218.889 -5396.91,5219.884 -5396.932,5220.881 -5396.888,5222.377 -5396.693,5224.361 -5396.355,5226.327 -5395.891,5228.266 -5395.314,5230.175 -5394.642,5232.053 -5393.887,5233.899 -5392.845,5236.164 -5391.711,5238.384 -5390.501,5240.564 -5388.965,5243.132 -5387.355,5245.653 -5385.684,5248.135 -5383.672,5250.988">
        <param key="womd_lane_id" value="204"/>
    </edge>
    <edge id="207" from="n13" to="n4" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5389.836,5255.432 -5396.546,5246.168 -5403.294,5236.931 -5410.079,5227.723 -5416.902,5218.541 -5423.76,5209.386 -5430.954,5199.862 -5437.886,5190.763 -5444.853,5181.691">
        <param key="womd_lane_id" value="207"/>
    </edge>
    <edge id="210" from="n15" to="n6" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5392.918,5257.654 -5399.655,5248.352 -5406.431,5239.078 -5413.245,5229.832 -5420.096,5220.613 -5426.983,5211.422 -5433.907,5202.257 -5440.866,5193.121 -5447.862,5184.011">
        <param key="womd_lane_id" value="210"/>
    </edge>
    <edge id="213" from="n15" to="n22" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5392.918,5257.654 -5394.993,5254.837 -5396.823,5252.46 -5398.709,5250.128 -5400.33,5248.226 -5402.344,5246.003 -5404.089,5244.214 -5405.902,5242.493 -5407.407,5241.177 -5408.966,5239.925 -5410.582,5238.748 -5412.259,5237.66 -5413.998,5236.673 -5415.798,5235.804 -5417.657,5235.067 -5419.566,5234.475 -5421.026,5234.132 -5422.503,5233.878 -5424.492,5233.677 -5426.491,5233.63 -5428.487,5233.728 -5430.473,5233.96 -5432.442,5234.31 -5434.388,5234.767 -5436.311,5235.316 -5438.209,5235.945 -5440.546,5236.828 -5442.848,5237.803 -5445.565,5239.073 -5448.238,5240.432 -5450.873,5241.865 -5453.474,5243.358 -5456.472,5245.163">
        <param key="womd_lane_id" value="213"/>
    </edge>
    <edge id="216" from="n21" to="n10" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5458.464,5241.927 -5447.895,5235.337 -5437.403,5228.626 -5426.988,5221.796 -5416.651,5214.849 -5406.393,5207.785 -5396.216,5200.605 -5386.123,5193.308 -5376.515,5186.191">
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="219" from="n21" to="n6" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5458.464,5241.927 -5455.51,5240.063 -5453.016,5238.406 -5450.567,5236.685 -5448.567,5235.192 -5446.615,5233.638 -5444.722,5232.014 -5442.901,5230.309 -5441.509,5228.878 -5440.188,5227.382 -5438.953,5225.814 -5437.822,5224.17 -5437.054,5222.886 -5436.585,5222.005 -5436.154,5221.104 -5435.586,5219.72 -5435.262,5218.776 -5434.984,5217.817 -5434.659,5216.357 -5434.446,5214.875 -5434.365,5213.881 -5434.334,5212.883 -5434.375,5211.387 -5434.459,5210.393 -5434.585,5209.403 -5434.849,5207.929 -5435.324,5205.991 -5435.924,5204.088 -5436.629,5202.22 -5437.424,5200.39 -5438.523,5198.15 -5439.718,5195.96 -5440.993,5193.815 -5442.334,5191.711 -5444.015,5189.234 -5445.76,5186.801 -5447.862,5184.011">
        <param key="womd_lane_id" value="219"/>
    </edge>
</edges>
