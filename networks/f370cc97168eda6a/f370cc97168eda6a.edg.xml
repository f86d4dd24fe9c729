<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="216" from="n0" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5182.993,-6691.722 5256.739,-6670.679">
        <param key="womd_lane_id" value="216"/>
    </edge>
    <edge id="217" from="J0" to="n1" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5255.734,-6667.154 5181.987,-6688.198">
        <param key="womd_lane_id" value="217"/>
    </edge>
    <edge id="218" from="n2" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5305.188,-6739.323 5283.581,-6676.601">
        <param key="womd_lane_id" value="218"/>
    </edge>
    <edge id="219" from="n3" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5308.654,-6738.129 5287.046,-6675.407">
        <param key="womd_lane_id" value="219"/>
    </edge>
    <edge id="220" from="n4" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5312.119,-6736.935 5290.511,-6674.214">
        <param key="womd_lane_id" value="220"/>
    </edge>
    <edge id="221" from="J0" to="n5" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5280.115,-6677.795 5301.723,-6740.517">
        <param key="womd_lane_id" value="221"/>
    </edge>
    <edge id="222" from="J0" to="n6" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5276.65,-6678.989 5298.258,-6741.711">
        <param key="womd_lane_id" value="222"/>
    </edge>
    <edge id="223" from="J0" to="n7" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5273.185,-6680.183 5294.792,-6742.904">
        <param key="womd_lane_id" value="223"/>
    </edge>
    <edge id="224" from="n8" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5357.578,-6647.116 5298.218,-6657.444">
        <param key="womd_lane_id" value="224"/>
    </edge>
    <edge id="225" from="J0" to="n9" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5298.847,-6661.055 5358.206,-6650.727">
        <param key="womd_lane_id" value="225"/>
    </edge>
    <edge id="226" from="n10" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5256.347,-6594.893 5271.65,-6650.598">
        <param key="womd_lane_id" value="226"/>
    </edge>
    <edge id="227" from="n11" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5252.813,-6595.863 5268.115,-6651.569">
        <param key="womd_lane_id" value="227"/>
    </edge>
    <edge id="228" from="n12" to="J0" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5249.279,-6596.834 5264.581,-6652.54">
        <param key="womd_lane_id" value="228"/>
    </edge>
    <edge id="229" from="J0" to="n13" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5275.184,-6649.628 5259.882,-6593.922">
        <param key="womd_lane_id" value="229"/>
    </edge>
    <edge id="230" from="J0" to="n14" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5278.718,-6648.657 5263.416,-6592.951">
        <param key="womd_lane_id" value="230"/>
    </edge>
    <edge id="231" from="J0" to="n15" priority="2" numLanes="1" speed="11.176" width="3.665" spreadType="center" disallow="pedestrian" shape="5282.253,-6647.686 5266.95,-6591.98">
        <param key="womd_lane_id" value="231"/>
    </edge>
</edges>
