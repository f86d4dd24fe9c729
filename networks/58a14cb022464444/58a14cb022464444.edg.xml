<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="180" from="n0" to="n1" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5490.066,5116.845 -5444.423,5176.027">
        <param key="womd_lane_id" value="180"/>
    </edge>
    <edge id="181" from="n2" to="n3" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5487.057,5114.525 -5441.414,5173.707">
        <param key="womd_lane_id" value="181"/>
    </edge>
    <edge id="182" from="n4" to="n5" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5484.049,5112.205 -5438.406,5171.387">
        <param key="womd_lane_id" value="182"/>
    </edge>
    <edge id="183" from="n6" to="n7" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5447.432,5178.348 -5493.075,5119.166">
        <param key="womd_lane_id" value="183"/>
    </edge>
    <edge id="184" from="n8" to="n9" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5450.44,5180.668 -5496.084,5121.486">
        <param key="womd_lane_id" value="184"/>
    </edge>
    <edge id="185" from="n10" to="n11" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5453.449,5182.989 -5499.092,5123.807">
        <param key="womd_lane_id" value="185"/>
    </edge>
    <edge id="186" from="n12" to="n13" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5316.999,5146.325 -5371.237,5186.983">
        <param key="womd_lane_id" value="186"/>
    </edge>
    <edge id="187" from="n14" to="n15" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5314.72,5149.365 -5368.958,5190.023">
        <param key="womd_lane_id" value="187"/>
    </edge>
    <edge id="188" from="n16" to="n17" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5373.516,5183.943 -5319.278,5143.285">
        <param key="womd_lane_id" value="188"/>
    </edge>
    <edge id="189" from="n18" to="n19" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5375.795,5180.903 -5321.557,5140.245">
        <param key="womd_lane_id" value="189"/>
    </edge>
    <edge id="190" from="n20" to="n21" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5344.84,5317.838 -5387.655,5258.457">
        <param key="womd_lane_id" value="190"/>
    </edge>
    <edge id="191" from="n22" to="n23" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5347.922,5320.061 -5390.737,5260.679">
        <param key="womd_lane_id" value="191"/>
    </edge>
    <edge id="192" from="n24" to="n25" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5351.004,5322.283 -5393.819,5262.901">
        <param key="womd_lane_id" value="192"/>
    </edge>
    <edge id="193" from="n26" to="n27" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5384.573,5256.235 -5341.758,5315.616">
        <param key="womd_lane_id" value="193"/>
    </edge>
    <edge id="194" from="n28" to="n29" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5381.491,5254.013 -5338.676,5313.394">
        <param key="womd_lane_id" value="194"/>
    </edge>
    <edge id="195" from="n30" to="n31" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5378.409,5251.791 -5335.594,5311.172">
        <param key="womd_lane_id" value="195"/>
    </edge>
    <edge id="196" from="n32" to="n33" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5520.906,5280.36 -5462.059,5244.14">
        <param key="womd_lane_id" value="196"/>
    </edge>
    <edge id="197" from="n34" to="n35" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5522.898,5277.124 -5464.051,5240.904">
        <param key="womd_lane_id" value="197"/>
    </edge>
    <edge id="198" from="n36" to="n37" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5460.068,5247.376 -5518.914,5283.596">
        <param key="womd_lane_id" value="198"/>
    </edge>
    <edge id="199" from="n38" to="n39" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5458.076,5250.612 -5516.923,5286.831">
        <param key="womd_lane_id" value="199"/>
    </edge>
    <edge id="200" from="n1" to="n26" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5444.423,5176.027 -5436.841,5185.899 -5429.297,5195.801 -5421.493,5206.13 -5414.029,5216.092 -5406.604,5226.083 -5399.219,5236.103 -5391.875,5246.154 -5384.573,5256.235">
        <param key="womd_lane_id" value="200"/>
    </edge>
    <edge id="203" from="n3" to="n28" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5441.414,5173.707 -5433.823,5183.591 -5426.27,5193.505 -5418.456,5203.847 -5410.983,5213.82 -5403.549,5223.824 -5396.155,5233.856 -5388.802,5243.919 -5381.491,5254.013">
        <param key="womd_lane_id" value="203"/>
    </edge>
    <edge id="206" from="n5" to="n18" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5438.406,5171.387 -5436.245,5174.134 -5434.346,5176.452 -5432.395,5178.726 -5430.385,5180.948 -5428.303,5183.103 -5426.505,5184.835 -5424.642,5186.497 -5423.098,5187.765 -5421.503,5188.966 -5419.852,5190.09 -5418.141,5191.121 -5416.371,5192.045 -5414.541,5192.844 -5412.655,5193.502 -5411.694,5193.773 -5410.722,5194.004 -5409.248,5194.271 -5407.76,5194.442 -5406.763,5194.503 -5405.765,5194.521 -5404.268,5194.47 -5402.281,5194.266 -5400.315,5193.916 -5398.376,5193.438 -5396.468,5192.847 -5394.594,5192.157 -5392.752,5191.383 -5390.496,5190.315 -5388.286,5189.152 -5385.692,5187.654 -5383.571,5186.336 -5381.072,5184.684 -5378.615,5182.969 -5375.795,5180.903">
        <param key="womd_lane_id" value="206"/>
    </edge>
    <edge id="209" from="n13" to="n36" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5371.237,5186.983 -5381.68,5194.717 -5392.616,5202.621 -5403.644,5210.397 -5414.76,5218.047 -5425.962,5225.571 -5437.248,5232.968 -5448.617,5240.237 -5460.068,5247.376">
        <param key="womd_lane_id" value="209"/>
    </edge>
    <edge id="212" from="n15" to="n30" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5368.958,5190.023 -5371.73,5192.146 -5374.066,5194.017 -5376.355,5195.944 -5378.588,5197.937 -5380.394,5199.656 -5382.14,5201.437 -5383.811,5203.287 -5385.083,5204.824 -5386.286,5206.415 -5387.407,5208.065 -5388.431,5209.777 -5389.342,5211.552 -5390.122,5213.388 -5390.611,5214.801 -5390.888,5215.759 -5391.125,5216.728 -5391.4,5218.199 -5391.578,5219.684 -5391.644,5220.68 -5391.666,5221.677 -5391.623,5223.172 -5391.429,5225.157 -5391.092,5227.123 -5390.627,5229.063 -5390.052,5230.973 -5389.38,5232.851 -5388.625,5234.698 -5387.583,5236.963 -5386.449,5239.184 -5385.238,5241.365 -5383.703,5243.933 -5382.093,5246.455 -5380.421,5248.938 -5378.409,5251.791">
        <param key="womd_lane_id" value="212"/>
    </edge>
    <edge id="215" from="n21" to="n6" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5387.655,5258.457 -5394.69,5248.742 -5402.061,5238.653 -5409.472,5228.594 -5416.924,5218.564 -5424.416,5208.565 -5432.249,5198.196 -5439.821,5188.257 -5447.432,5178.348">
        <param key="womd_lane_id" value="215"/>
    </edge>
    <edge id="218" from="n23" to="n8" priority="2" numLanes="1" speed="22.352" width="3.8" spreadType="center" disallow="pedestrian" shape="-5390.737,5260.679 -5397.764,5250.976 -5405.125,5240.899 -5412.528,5230.852 -5419.971,5220.835 -5427.453,5210.848 -5435.276,5200.493 -5442.839,5190.565 -5450.44,5180.668">
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="221" from="n25" to="n38" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5393.819,5262.901 -5395.888,5260.093 -5397.713,5257.725 -5399.593,5255.401 -5401.539,5253.131 -5403.561,5250.928 -5405.313,5249.157 -5407.135,5247.457 -5408.647,5246.159 -5410.214,5244.926 -5411.837,5243.771 -5413.521,5242.704 -5415.266,5241.742 -5417.072,5240.898 -5418.933,5240.186 -5420.843,5239.618 -5422.302,5239.293 -5423.778,5239.054 -5425.762,5238.873 -5427.755,5238.842 -5429.745,5238.952 -5431.723,5239.193 -5433.684,5239.55 -5435.623,5240.01 -5438.014,5240.71 -5439.899,5241.357 -5442.222,5242.257 -5444.51,5243.243 -5447.213,5244.522 -5449.874,5245.886 -5452.497,5247.32 -5455.088,5248.811 -5458.076,5250.612">
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="224" from="n33" to="n16" priority="2" numLanes="1" speed="15.646" width="3.8" spreadType="center" disallow="pedestrian" shape="-5462.059,5244.14 -5450.646,5237.024 -5439.313,5229.779 -5428.064,5222.406 -5416.898,5214.907 -5405.818,5207.281 -5394.826,5199.53 -5383.925,5191.651 -5373.516,5183.943">
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="227" from="n35" to="n10" priority="2" numLanes="1" speed="11.176" width="3.8" spreadType="center" disallow="pedestrian" shape="-5464.051,5240.904 -5461.097,5239.04 -5458.603,5237.383 -5456.154,5235.662 -5454.155,5234.169 -5452.203,5232.616 -5450.309,5230.991 -5448.488,5229.286 -5447.096,5227.855 -5445.775,5226.359 -5444.54,5224.791 -5443.409,5223.148 -5442.641,5221.863 -5442.172,5220.982 -5441.741,5220.082 -5441.173,5218.697 -5440.849,5217.753 -5440.571,5216.795 -5440.246,5215.334 -5440.033,5213.852 -5439.952,5212.858 -5439.921,5211.86 -5439.962,5210.364 -5440.046,5209.37 -5440.173,5208.38 -5440.436,5206.906 -5440.911,5204.968 -5441.511,5203.065 -5442.216,5201.198 -5443.011,5199.367 -5444.11,5197.127 -5445.305,5194.937 -5446.58,5192.793 -5447.921,5190.689 -5449.602,5188.211 -5451.347,5185.778 -5453.449,5182.989">
        <param key="womd_lane_id" value="227"/>
    </edge>
</edges>
