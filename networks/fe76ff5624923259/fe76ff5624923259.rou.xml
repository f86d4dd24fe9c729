<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.80x0.73" vClass="bicycle" length="1.80" width="0.73" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.67x0.83" vClass="ignoring" length="0.67" width="0.83" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.22x2.04" vClass="passenger" length="4.22" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x1.93" vClass="passenger" length="4.23" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x1.88" vClass="passenger" length="4.31" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.12" vClass="passenger" length="4.35" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.46x1.99" vClass="passenger" length="4.46" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.52x2.02" vClass="passenger" length="4.52" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x1.91" vClass="passenger" length="4.76" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.84x2.08" vClass="passenger" length="4.84" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.92x1.84" vClass="passenger" length="4.92" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.06x1.91" vClass="passenger" length="5.06" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x1.96" vClass="passenger" length="5.21" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.46x2.54" vClass="passenger" length="8.46" width="2.54" minGap="0.5" guiShape="passenger"/>
    <vehicle id="1957" type="veh_passenger_4.76x1.91" depart="0.0" departLane="0" departPos="59.78" departSpeed="10.37">
        <route edges="258"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="2009" type="veh_passenger_4.35x2.12" depart="0.0" departLane="0" departPos="63.48" departSpeed="10.97">
        <route edges="261 258"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="2478" type="veh_passenger_4.22x2.04" depart="0.0" departLane="0" departPos="72.23" departSpeed="0.00">
        <route edges="257 262"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="3046" type="veh_passenger_4.46x1.99" depart="0.0" departLane="0" departPos="65.64" departSpeed="0.00">
        <route edges="257 262"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="3051" type="veh_passenger_4.52x2.02" depart="0.0" departLane="0" departPos="47.71" departSpeed="0.01">
        <route edges="257"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="3863" type="veh_passenger_4.31x1.88" depart="0.0" departLane="0" departPos="72.23" departSpeed="0.00">
        <route edges="257 260"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="4299" type="ped_ignoring_0.67x0.83" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="260"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="4565" type="veh_passenger_8.46x2.54" depart="0.0" departLane="0" departPos="58.68" departSpeed="0.00">
        <route edges="257"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="4613" type="veh_passenger_4.23x1.93" depart="0.0" departLane="0" departPos="66.30" departSpeed="8.75">
        <route edges="259 262"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="4888" type="veh_passenger_5.21x1.96" depart="0.0" departLane="0" departPos="40.64" departSpeed="0.06">
        <route edges="257"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="352" type="veh_passenger_5.06x1.91" depart="1.3" departLane="0" departPos="5.17" departSpeed="11.14">
        <route edges="259 262"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="438" type="cyc_bicycle_1.80x0.73" depart="1.8" departLane="0" departPos="1.90" departSpeed="5.70">
        <route edges="257"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="3648" type="veh_passenger_4.92x1.84" depart="6.0" departLane="0" departPos="5.02" departSpeed="10.85">
        <route edges="259"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="1625" type="veh_passenger_4.84x2.08" depart="7.9" departLane="0" departPos="4.93" departSpeed="10.72">
        <route edges="257"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
</routes>
