<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ped_ignoring_0.74x0.55" vClass="ignoring" length="0.74" width="0.55" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.85x0.81" vClass="ignoring" length="0.85" width="0.81" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.11x1.88" vClass="passenger" length="4.11" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.99" vClass="passenger" length="4.26" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.84" vClass="passenger" length="4.30" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x2.08" vClass="passenger" length="4.31" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.99" vClass="passenger" length="4.48" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.50x1.94" vClass="passenger" length="4.50" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x1.87" vClass="passenger" length="4.58" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.63x2.01" vClass="passenger" length="4.63" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.78x1.95" vClass="passenger" length="4.78" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.98x2.07" vClass="passenger" length="4.98" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x2.03" vClass="passenger" length="5.21" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x1.80" vClass="passenger" length="5.33" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.34x2.06" vClass="passenger" length="5.34" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.87" vClass="passenger" length="5.37" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x2.02" vClass="passenger" length="5.38" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x2.02" vClass="passenger" length="5.39" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.48x2.47" vClass="passenger" length="6.48" width="2.47" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.67x2.58" vClass="passenger" length="7.67" width="2.58" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.41x2.50" vClass="passenger" length="8.41" width="2.50" minGap="0.5" guiShape="passenger"/>
    <vehicle id="237" type="veh_passenger_4.98x2.07" depart="0.0" departLane="0" departPos="49.45" departSpeed="11.18">
        <route edges="218 214"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="665" type="ped_ignoring_0.74x0.55" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="221"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="939" type="veh_passenger_4.26x1.99" depart="0.0" departLane="0" departPos="62.74" departSpeed="8.89">
        <route edges="219 215"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1071" type="veh_passenger_5.33x1.80" depart="0.0" departLane="0" departPos="17.72" departSpeed="11.18">
        <route edges="223"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1423" type="veh_passenger_5.37x1.87" depart="0.0" departLane="0" departPos="66.39" departSpeed="9.46">
        <route edges="220"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="1884" type="veh_passenger_5.34x2.06" depart="0.0" departLane="0" departPos="62.05" departSpeed="1.56">
        <route edges="216 223"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2229" type="veh_passenger_4.78x1.95" depart="0.0" departLane="0" departPos="58.90" departSpeed="11.18">
        <route edges="223"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2436" type="veh_passenger_5.38x2.02" depart="0.0" departLane="0" departPos="67.41" departSpeed="6.73">
        <route edges="212 220"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2591" type="veh_passenger_7.67x2.58" depart="0.0" departLane="0" departPos="58.73" departSpeed="10.03">
        <route edges="215"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="3170" type="veh_passenger_4.48x1.99" depart="0.0" departLane="0" departPos="67.41" departSpeed="7.19">
        <route edges="213 221"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="3406" type="ped_ignoring_0.85x0.81" depart="0.0" departLane="0" departPos="0.42" departSpeed="0.00">
        <route edges="217"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="3426" type="veh_passenger_4.30x1.84" depart="0.0" departLane="0" departPos="44.07" departSpeed="10.18">
        <route edges="219 215"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="3820" type="veh_passenger_4.31x2.08" depart="0.0" departLane="0" departPos="53.10" departSpeed="1.85">
        <route edges="216 223"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="4181" type="veh_passenger_4.63x2.01" depart="0.0" departLane="0" departPos="62.05" departSpeed="10.78">
        <route edges="216 223"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="4802" type="veh_passenger_8.41x2.50" depart="0.0" departLane="0" departPos="31.93" departSpeed="11.18">
        <route edges="215"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="4945" type="veh_passenger_5.21x2.03" depart="0.0" departLane="0" departPos="13.13" departSpeed="11.18">
        <route edges="218"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="1635" type="veh_passenger_4.50x1.94" depart="0.2" departLane="0" departPos="4.60" departSpeed="10.13">
        <route edges="219"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="4328" type="veh_passenger_4.11x1.88" depart="3.8" departLane="0" departPos="4.22" departSpeed="11.18">
        <route edges="218"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="3883" type="veh_passenger_5.39x2.02" depart="5.9" departLane="0" departPos="5.50" departSpeed="11.18">
        <route edges="218"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="1962" type="veh_passenger_4.58x1.87" depart="6.0" departLane="0" departPos="4.68" departSpeed="11.18">
        <route edges="219"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="1002" type="veh_passenger_6.48x2.47" depart="6.8" departLane="0" departPos="6.58" departSpeed="9.71">
        <route edges="213"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
</routes>
