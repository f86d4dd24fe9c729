<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.64x0.74" vClass="bicycle" length="1.64" width="0.74" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.80x0.73" vClass="bicycle" length="1.80" width="0.73" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.90x0.87" vClass="bicycle" length="1.90" width="0.87" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.13x2.14" vClass="passenger" length="4.13" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.15x2.10" vClass="passenger" length="4.15" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.17x2.11" vClass="passenger" length="4.17" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.98" vClass="passenger" length="4.19" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x1.88" vClass="passenger" length="4.23" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x2.05" vClass="passenger" length="4.23" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.84" vClass="passenger" length="4.26" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.95" vClass="passenger" length="4.26" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x2.11" vClass="passenger" length="4.27" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x2.05" vClass="passenger" length="4.31" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x2.11" vClass="passenger" length="4.36" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x2.11" vClass="passenger" length="4.37" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.38x1.96" vClass="passenger" length="4.38" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.47x2.06" vClass="passenger" length="4.47" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.50x2.05" vClass="passenger" length="4.50" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x1.98" vClass="passenger" length="4.53" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.02" vClass="passenger" length="4.53" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x2.11" vClass="passenger" length="4.57" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.97" vClass="passenger" length="4.61" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.64x2.04" vClass="passenger" length="4.64" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x1.97" vClass="passenger" length="4.66" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x2.00" vClass="passenger" length="4.66" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x1.98" vClass="passenger" length="4.68" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x1.99" vClass="passenger" length="4.70" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.83x1.83" vClass="passenger" length="4.83" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x2.01" vClass="passenger" length="4.86" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x1.96" vClass="passenger" length="4.88" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x1.83" vClass="passenger" length="4.90" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x1.99" vClass="passenger" length="4.90" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.01" vClass="passenger" length="4.96" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.97x1.91" vClass="passenger" length="4.97" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x1.99" vClass="passenger" length="5.00" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.06x2.14" vClass="passenger" length="5.06" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.08x1.81" vClass="passenger" length="5.08" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.14x1.87" vClass="passenger" length="5.14" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.16x2.01" vClass="passenger" length="5.16" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x2.10" vClass="passenger" length="5.27" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.28x1.84" vClass="passenger" length="5.28" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x1.90" vClass="passenger" length="5.31" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x2.00" vClass="passenger" length="5.37" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x2.12" vClass="passenger" length="5.37" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.09x2.30" vClass="passenger" length="7.09" width="2.30" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.52x2.48" vClass="passenger" length="8.52" width="2.48" minGap="0.5" guiShape="passenger"/>
    <vehicle id="210" type="veh_passenger_7.09x2.30" depart="0.0" departLane="0" departPos="71.31" departSpeed="0.00">
        <route edges="285"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="276" type="veh_passenger_4.66x1.97" depart="0.0" departLane="0" departPos="56.13" departSpeed="0.00">
        <route edges="282"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="303" type="veh_passenger_4.70x1.99" depart="0.0" departLane="0" departPos="10.35" departSpeed="10.80">
        <route edges="282"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="401" type="veh_passenger_4.83x1.83" depart="0.0" departLane="0" departPos="64.17" departSpeed="0.00">
        <route edges="290"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="433" type="veh_passenger_4.97x1.91" depart="0.0" departLane="0" departPos="49.27" departSpeed="0.00">
        <route edges="291"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="625" type="veh_passenger_5.14x1.87" depart="0.0" departLane="0" departPos="56.83" departSpeed="0.00">
        <route edges="291"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="1129" type="veh_passenger_4.57x2.11" depart="0.0" departLane="0" departPos="41.97" departSpeed="0.04">
        <route edges="291"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="1199" type="veh_passenger_4.66x2.00" depart="0.0" departLane="0" departPos="75.75" departSpeed="9.04">
        <route edges="286 279"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="1297" type="veh_passenger_4.38x1.96" depart="0.0" departLane="0" departPos="11.72" departSpeed="9.46">
        <route edges="281"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="1490" type="veh_passenger_4.53x2.02" depart="0.0" departLane="0" departPos="34.46" departSpeed="0.50">
        <route edges="291"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="2150" type="veh_passenger_4.26x1.95" depart="0.0" departLane="0" departPos="65.18" departSpeed="0.00">
        <route edges="278 289"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="2304" type="veh_passenger_4.64x2.04" depart="0.0" departLane="0" departPos="75.75" departSpeed="12.00">
        <route edges="286 279"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="2434" type="veh_passenger_5.27x2.10" depart="0.0" departLane="0" departPos="62.55" departSpeed="0.00">
        <route edges="281"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="2457" type="veh_passenger_4.15x2.10" depart="0.0" departLane="0" departPos="48.56" departSpeed="0.00">
        <route edges="281"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="2470" type="veh_passenger_8.52x2.48" depart="0.0" departLane="0" departPos="45.67" departSpeed="10.80">
        <route edges="283"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="2692" type="veh_passenger_4.68x1.98" depart="0.0" departLane="0" departPos="64.24" departSpeed="0.00">
        <route edges="291"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="2710" type="veh_passenger_4.90x1.83" depart="0.0" departLane="0" departPos="65.18" departSpeed="11.75">
        <route edges="277 288"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="2815" type="cyc_bicycle_1.80x0.73" depart="0.0" departLane="0" departPos="19.88" departSpeed="6.68">
        <route edges="278"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="2838" type="veh_passenger_4.23x2.05" depart="0.0" departLane="0" departPos="63.07" departSpeed="0.00">
        <route edges="282"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="3084" type="veh_passenger_5.28x1.84" depart="0.0" departLane="0" departPos="35.89" departSpeed="9.16">
        <route edges="292"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="3108" type="cyc_bicycle_1.64x0.74" depart="0.0" departLane="0" departPos="11.91" departSpeed="5.68">
        <route edges="278"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="3152" type="cyc_bicycle_1.90x0.87" depart="0.0" departLane="0" departPos="34.21" departSpeed="5.74">
        <route edges="282"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="3171" type="veh_passenger_5.16x2.01" depart="0.0" departLane="0" departPos="45.43" departSpeed="9.67">
        <route edges="278 289"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="3237" type="veh_passenger_4.88x1.96" depart="0.0" departLane="0" departPos="66.09" departSpeed="2.50">
        <route edges="281 292"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="3289" type="veh_passenger_4.61x1.97" depart="0.0" departLane="0" departPos="49.34" departSpeed="0.02">
        <route edges="290"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="3389" type="veh_passenger_5.31x1.90" depart="0.0" departLane="0" departPos="61.72" departSpeed="12.78">
        <route edges="277 288"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="3973" type="veh_passenger_4.27x2.11" depart="0.0" departLane="0" departPos="55.28" departSpeed="0.00">
        <route edges="281"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="4344" type="veh_passenger_4.90x1.99" depart="0.0" departLane="0" departPos="61.84" departSpeed="0.00">
        <route edges="276"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="4357" type="veh_passenger_4.53x1.98" depart="0.0" departLane="0" departPos="75.75" departSpeed="12.01">
        <route edges="287 280"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="4450" type="veh_passenger_5.00x1.99" depart="0.0" departLane="0" departPos="34.80" departSpeed="0.01">
        <route edges="281"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="4541" type="veh_passenger_4.17x2.11" depart="0.0" departLane="0" departPos="41.90" departSpeed="0.00">
        <route edges="281"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="4714" type="veh_passenger_5.08x1.81" depart="0.0" departLane="0" departPos="56.71" departSpeed="0.00">
        <route edges="290"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="4822" type="veh_passenger_5.37x2.12" depart="0.0" departLane="0" departPos="37.05" departSpeed="14.10">
        <route edges="277 288"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="4982" type="veh_passenger_4.96x2.01" depart="0.0" departLane="0" departPos="65.18" departSpeed="0.89">
        <route edges="278 289"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="4739" type="veh_passenger_4.23x1.88" depart="1.0" departLane="0" departPos="4.33" departSpeed="17.88">
        <route edges="277 288"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="936" type="veh_passenger_4.19x1.98" depart="3.6" departLane="0" departPos="4.29" departSpeed="17.88">
        <route edges="277 288"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2779" type="veh_passenger_4.37x2.11" depart="4.2" departLane="0" departPos="4.47" departSpeed="11.18">
        <route edges="282"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="4329" type="veh_passenger_5.06x2.14" depart="4.8" departLane="0" departPos="5.16" departSpeed="11.18">
        <route edges="290"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="48" type="veh_passenger_4.50x2.05" depart="6.4" departLane="0" departPos="4.60" departSpeed="20.12">
        <route edges="286"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="3454" type="veh_passenger_4.26x1.84" depart="6.8" departLane="0" departPos="4.36" departSpeed="20.12">
        <route edges="287"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="2333" type="veh_passenger_4.13x2.14" depart="6.9" departLane="0" departPos="4.24" departSpeed="9.98">
        <route edges="282"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="1500" type="veh_passenger_4.36x2.11" depart="7.0" departLane="0" departPos="4.45" departSpeed="19.39">
        <route edges="286"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="4738" type="veh_passenger_4.47x2.06" depart="7.5" departLane="0" departPos="4.57" departSpeed="16.02">
        <route edges="278"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="2812" type="veh_passenger_4.86x2.01" depart="7.9" departLane="0" departPos="4.96" departSpeed="17.88">
        <route edges="277"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="2535" type="veh_passenger_5.37x2.00" depart="8.3" departLane="0" departPos="5.47" departSpeed="18.89">
        <route edges="286"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="1658" type="veh_passenger_4.31x2.05" depart="8.8" departLane="0" departPos="4.41" departSpeed="20.12">
        <route edges="287"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
</routes>
