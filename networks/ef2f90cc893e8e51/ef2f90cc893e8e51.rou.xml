<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="veh_passenger_4.22x2.05" vClass="passenger" length="4.22" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.03" vClass="passenger" length="4.43" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.15" vClass="passenger" length="4.43" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x1.95" vClass="passenger" length="4.57" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.72x1.99" vClass="passenger" length="4.72" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.83x1.82" vClass="passenger" length="4.83" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x1.83" vClass="passenger" length="4.86" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x1.92" vClass="passenger" length="5.11" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.00" vClass="passenger" length="5.15" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.03" vClass="passenger" length="5.15" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.30x2.03" vClass="passenger" length="5.30" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x2.03" vClass="passenger" length="5.32" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.98" vClass="passenger" length="5.37" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.13x2.32" vClass="passenger" length="6.13" width="2.32" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.75x2.29" vClass="passenger" length="6.75" width="2.29" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.96x2.32" vClass="passenger" length="6.96" width="2.32" minGap="0.5" guiShape="passenger"/>
    <vehicle id="1069" type="veh_passenger_4.83x1.82" depart="0.0" departLane="0" departPos="35.19" departSpeed="10.27">
        <route edges="194"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1286" type="veh_passenger_6.75x2.29" depart="0.0" departLane="0" departPos="57.56" departSpeed="0.89">
        <route edges="184 191"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1542" type="veh_passenger_5.30x2.03" depart="0.0" departLane="0" departPos="42.63" departSpeed="9.19">
        <route edges="189"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1685" type="veh_passenger_4.22x2.05" depart="0.0" departLane="0" departPos="76.04" departSpeed="5.93">
        <route edges="192 188"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="2291" type="veh_passenger_4.43x2.03" depart="0.0" departLane="0" departPos="72.78" departSpeed="0.00">
        <route edges="187 195"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2675" type="veh_passenger_4.72x1.99" depart="0.0" departLane="0" departPos="16.80" departSpeed="11.03">
        <route edges="185"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="3405" type="veh_passenger_5.32x2.03" depart="0.0" departLane="0" departPos="72.78" departSpeed="4.88">
        <route edges="186 194"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="4500" type="veh_passenger_4.57x1.95" depart="0.0" departLane="0" departPos="57.56" departSpeed="11.17">
        <route edges="184 191"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="4659" type="veh_passenger_6.96x2.32" depart="0.0" departLane="0" departPos="71.46" departSpeed="6.47">
        <route edges="192 191"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="1827" type="veh_passenger_5.15x2.03" depart="0.4" departLane="0" departPos="5.25" departSpeed="11.18">
        <route edges="190 185"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2174" type="veh_passenger_5.37x1.98" depart="1.8" departLane="0" departPos="5.47" departSpeed="11.18">
        <route edges="184"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="398" type="veh_passenger_5.11x1.92" depart="2.2" departLane="0" departPos="5.21" departSpeed="11.18">
        <route edges="187"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="1642" type="veh_passenger_5.15x2.00" depart="4.2" departLane="0" departPos="5.25" departSpeed="11.18">
        <route edges="187"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2997" type="veh_passenger_4.43x2.15" depart="7.0" departLane="0" departPos="4.53" departSpeed="11.18">
        <route edges="187"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="3374" type="veh_passenger_4.86x1.83" depart="8.5" departLane="0" departPos="4.96" departSpeed="11.18">
        <route edges="184"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="59" type="veh_passenger_6.13x2.32" depart="8.9" departLane="0" departPos="3.17" departSpeed="11.18">
        <route edges="187"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
</routes>
