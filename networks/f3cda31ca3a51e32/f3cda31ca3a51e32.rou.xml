<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.66x0.83" vClass="bicycle" length="1.66" width="0.83" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.74x0.80" vClass="bicycle" length="1.74" width="0.80" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.56x0.88" vClass="ignoring" length="0.56" width="0.88" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.57x0.69" vClass="ignoring" length="0.57" width="0.69" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.77x0.59" vClass="ignoring" length="0.77" width="0.59" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.12x2.14" vClass="passenger" length="4.12" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x2.11" vClass="passenger" length="4.13" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.17x1.81" vClass="passenger" length="4.17" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.86" vClass="passenger" length="4.19" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.99" vClass="passenger" length="4.19" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.24x2.06" vClass="passenger" length="4.24" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.34x2.01" vClass="passenger" length="4.34" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.46x2.06" vClass="passenger" length="4.46" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x2.12" vClass="passenger" length="4.48" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x1.80" vClass="passenger" length="4.59" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x1.95" vClass="passenger" length="4.77" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.84x1.93" vClass="passenger" length="4.84" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.99x1.95" vClass="passenger" length="4.99" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x1.98" vClass="passenger" length="5.05" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x2.13" vClass="passenger" length="5.12" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.20x1.93" vClass="passenger" length="5.20" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x1.92" vClass="passenger" length="5.23" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.08" vClass="passenger" length="5.24" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.30x2.01" vClass="passenger" length="5.30" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x1.85" vClass="passenger" length="5.31" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x1.96" vClass="passenger" length="5.31" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.75x2.41" vClass="passenger" length="6.75" width="2.41" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.28x2.55" vClass="passenger" length="9.28" width="2.55" minGap="0.5" guiShape="passenger"/>
    <vehicle id="74" type="veh_passenger_5.20x1.93" depart="0.0" departLane="0" departPos="56.25" departSpeed="0.02">
        <route edges="271"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="261" type="veh_passenger_4.48x2.12" depart="0.0" departLane="0" departPos="49.18" departSpeed="0.00">
        <route edges="273"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="318" type="veh_passenger_5.05x1.98" depart="0.0" departLane="0" departPos="60.07" departSpeed="0.00">
        <route edges="269"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="422" type="veh_passenger_6.75x2.41" depart="0.0" departLane="0" departPos="44.05" departSpeed="0.00">
        <route edges="269"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1246" type="veh_passenger_4.77x1.95" depart="0.0" departLane="0" departPos="10.11" departSpeed="11.81">
        <route edges="270"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="1665" type="veh_passenger_5.23x1.92" depart="0.0" departLane="0" departPos="62.39" departSpeed="0.00">
        <route edges="271 270"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2179" type="veh_passenger_5.31x1.96" depart="0.0" departLane="0" departPos="55.93" departSpeed="6.65">
        <route edges="267 272"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2311" type="veh_passenger_5.12x2.13" depart="0.0" departLane="0" departPos="52.48" departSpeed="0.00">
        <route edges="269"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2495" type="veh_passenger_4.13x2.11" depart="0.0" departLane="0" departPos="55.98" departSpeed="0.00">
        <route edges="273"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="2552" type="veh_passenger_4.24x2.06" depart="0.0" departLane="0" departPos="62.39" departSpeed="0.00">
        <route edges="271 274"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="2575" type="veh_passenger_4.59x1.80" depart="0.0" departLane="0" departPos="70.19" departSpeed="4.89">
        <route edges="267 272"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="2845" type="ped_ignoring_0.57x0.69" depart="0.0" departLane="0" departPos="6.94" departSpeed="0.00">
        <route edges="268"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="2984" type="veh_passenger_9.28x2.55" depart="0.0" departLane="0" departPos="39.80" departSpeed="0.00">
        <route edges="273"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3401" type="veh_passenger_4.34x2.01" depart="0.0" departLane="0" departPos="70.19" departSpeed="7.78">
        <route edges="267 274"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="3481" type="veh_passenger_4.19x1.86" depart="0.0" departLane="0" departPos="22.54" departSpeed="8.76">
        <route edges="271"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="3658" type="cyc_bicycle_1.66x0.83" depart="0.0" departLane="0" departPos="20.82" departSpeed="5.62">
        <route edges="267"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="3694" type="veh_passenger_4.84x1.93" depart="0.0" departLane="0" departPos="45.59" departSpeed="2.53">
        <route edges="271"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="3839" type="ped_ignoring_0.77x0.59" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="274"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="3951" type="veh_passenger_4.99x1.95" depart="0.0" departLane="0" departPos="35.67" departSpeed="0.00">
        <route edges="269"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="4004" type="veh_passenger_5.30x2.01" depart="0.0" departLane="0" departPos="67.75" departSpeed="0.00">
        <route edges="269"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="4206" type="cyc_bicycle_1.74x0.80" depart="0.0" departLane="0" departPos="11.30" departSpeed="4.95">
        <route edges="272"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="4632" type="ped_ignoring_0.56x0.88" depart="0.0" departLane="0" departPos="58.09" departSpeed="0.00">
        <route edges="273"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="4863" type="veh_passenger_5.24x2.08" depart="0.0" departLane="0" departPos="69.98" departSpeed="6.94">
        <route edges="267 272"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="4876" type="veh_passenger_4.12x2.14" depart="0.0" departLane="0" departPos="37.78" departSpeed="8.12">
        <route edges="267 274"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="957" type="veh_passenger_4.17x1.81" depart="1.5" departLane="0" departPos="4.27" departSpeed="10.99">
        <route edges="267"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2212" type="veh_passenger_4.46x2.06" depart="2.1" departLane="0" departPos="4.56" departSpeed="11.18">
        <route edges="271"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2613" type="veh_passenger_5.31x1.85" depart="4.9" departLane="0" departPos="5.41" departSpeed="11.18">
        <route edges="267"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="517" type="veh_passenger_4.19x1.99" depart="7.3" departLane="0" departPos="4.29" departSpeed="11.18">
        <route edges="267"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
</routes>
