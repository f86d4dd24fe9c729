<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.75x0.70" vClass="bicycle" length="1.75" width="0.70" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.13x1.85" vClass="passenger" length="4.13" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x2.10" vClass="passenger" length="4.19" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.95" vClass="passenger" length="4.30" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x2.07" vClass="passenger" length="4.37" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.38x1.99" vClass="passenger" length="4.38" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.39x1.87" vClass="passenger" length="4.39" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.00" vClass="passenger" length="4.43" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x2.09" vClass="passenger" length="4.45" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.10" vClass="passenger" length="4.53" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.63x1.84" vClass="passenger" length="4.63" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.63x2.09" vClass="passenger" length="4.63" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x1.98" vClass="passenger" length="4.68" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x1.93" vClass="passenger" length="4.77" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x2.12" vClass="passenger" length="4.77" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.90" vClass="passenger" length="4.80" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x2.07" vClass="passenger" length="4.86" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.89x2.12" vClass="passenger" length="4.89" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.99x1.92" vClass="passenger" length="4.99" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x2.13" vClass="passenger" length="5.05" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x1.98" vClass="passenger" length="5.10" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x1.86" vClass="passenger" length="5.13" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.01" vClass="passenger" length="5.13" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.19x1.93" vClass="passenger" length="5.19" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x1.84" vClass="passenger" length="5.23" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.14" vClass="passenger" length="5.24" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.35x2.14" vClass="passenger" length="5.35" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vehicle id="124" type="veh_passenger_5.19x1.93" depart="0.0" departLane="0" departPos="57.32" departSpeed="0.83">
        <route edges="264"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="352" type="veh_passenger_4.89x2.12" depart="0.0" departLane="0" departPos="57.52" departSpeed="0.00">
        <route edges="265"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="442" type="veh_passenger_4.86x2.07" depart="0.0" departLane="0" departPos="76.87" departSpeed="11.18">
        <route edges="269 266"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="585" type="veh_passenger_4.39x1.87" depart="0.0" departLane="0" departPos="59.64" departSpeed="0.00">
        <route edges="274"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="654" type="veh_passenger_5.13x2.01" depart="0.0" departLane="0" departPos="49.18" departSpeed="2.85">
        <route edges="265"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="756" type="veh_passenger_4.13x1.85" depart="0.0" departLane="0" departPos="76.87" departSpeed="11.18">
        <route edges="269 266"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="830" type="veh_passenger_5.05x2.13" depart="0.0" departLane="0" departPos="79.41" departSpeed="0.00">
        <route edges="260 275"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="865" type="veh_passenger_5.10x1.98" depart="0.0" departLane="0" departPos="57.40" departSpeed="0.00">
        <route edges="262"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="1049" type="cyc_bicycle_1.75x0.70" depart="0.0" departLane="0" departPos="73.85" departSpeed="0.01">
        <route edges="260 270"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="1086" type="veh_passenger_4.30x1.95" depart="0.0" departLane="0" departPos="39.47" departSpeed="8.55">
        <route edges="273"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="1283" type="veh_passenger_5.24x2.14" depart="0.0" departLane="0" departPos="50.95" departSpeed="1.21">
        <route edges="272"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="1964" type="veh_passenger_4.63x2.09" depart="0.0" departLane="0" departPos="45.38" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="2525" type="veh_passenger_4.77x1.93" depart="0.0" departLane="0" departPos="52.58" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="2637" type="veh_passenger_5.35x2.14" depart="0.0" departLane="0" departPos="76.87" departSpeed="9.60">
        <route edges="269 266"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="3443" type="veh_passenger_4.45x2.09" depart="0.0" departLane="0" departPos="59.61" departSpeed="0.00">
        <route edges="273"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3979" type="veh_passenger_4.53x2.10" depart="0.0" departLane="0" departPos="59.56" departSpeed="0.00">
        <route edges="272"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="4253" type="veh_passenger_4.63x1.84" depart="0.0" departLane="0" departPos="61.64" departSpeed="0.19">
        <route edges="260"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="4420" type="veh_passenger_4.80x1.90" depart="0.0" departLane="0" departPos="25.66" departSpeed="9.31">
        <route edges="260"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="4529" type="veh_passenger_4.38x1.99" depart="0.0" departLane="0" departPos="59.65" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="4549" type="veh_passenger_5.23x1.84" depart="0.0" departLane="0" departPos="69.55" departSpeed="0.05">
        <route edges="260"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="4581" type="veh_passenger_5.13x1.86" depart="0.0" departLane="0" departPos="34.45" departSpeed="6.95">
        <route edges="272"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="4748" type="veh_passenger_4.43x2.00" depart="0.0" departLane="0" departPos="66.27" departSpeed="9.49">
        <route edges="269 261"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="4978" type="veh_passenger_4.77x2.12" depart="0.0" departLane="0" departPos="49.00" departSpeed="4.17">
        <route edges="260"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="4808" type="veh_passenger_4.19x2.10" depart="0.9" departLane="0" departPos="4.29" departSpeed="20.12">
        <route edges="263"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="2357" type="veh_passenger_4.68x1.98" depart="2.8" departLane="0" departPos="4.78" departSpeed="10.49">
        <route edges="269"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="3500" type="veh_passenger_4.37x2.07" depart="5.4" departLane="0" departPos="4.47" departSpeed="11.18">
        <route edges="260"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="1276" type="veh_passenger_4.99x1.92" depart="5.6" departLane="0" departPos="5.09" departSpeed="11.18">
        <route edges="269"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
</routes>
