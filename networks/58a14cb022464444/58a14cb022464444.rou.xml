<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.61x0.79" vClass="bicycle" length="1.61" width="0.79" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.74x0.85" vClass="bicycle" length="1.74" width="0.85" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.83x0.62" vClass="bicycle" length="1.83" width="0.62" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.89x0.88" vClass="bicycle" length="1.89" width="0.88" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.10x2.06" vClass="passenger" length="4.10" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.10x2.09" vClass="passenger" length="4.10" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.11x1.98" vClass="passenger" length="4.11" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.97" vClass="passenger" length="4.13" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x1.91" vClass="passenger" length="4.14" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x1.97" vClass="passenger" length="4.14" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x2.03" vClass="passenger" length="4.14" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.15x1.86" vClass="passenger" length="4.15" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x1.89" vClass="passenger" length="4.21" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.22x1.94" vClass="passenger" length="4.22" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.24x2.03" vClass="passenger" length="4.24" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.25x1.87" vClass="passenger" length="4.25" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.88" vClass="passenger" length="4.26" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x2.15" vClass="passenger" length="4.26" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x2.05" vClass="passenger" length="4.27" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.28x1.88" vClass="passenger" length="4.28" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x2.06" vClass="passenger" length="4.29" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.80" vClass="passenger" length="4.30" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x2.06" vClass="passenger" length="4.30" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x1.91" vClass="passenger" length="4.31" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x2.05" vClass="passenger" length="4.31" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.32x1.82" vClass="passenger" length="4.32" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.32x1.98" vClass="passenger" length="4.32" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x1.97" vClass="passenger" length="4.33" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x2.07" vClass="passenger" length="4.33" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x1.81" vClass="passenger" length="4.37" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.40x1.87" vClass="passenger" length="4.40" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.41x1.81" vClass="passenger" length="4.41" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.02" vClass="passenger" length="4.43" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.44x1.91" vClass="passenger" length="4.44" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.44x1.95" vClass="passenger" length="4.44" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.46x1.81" vClass="passenger" length="4.46" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.47x2.10" vClass="passenger" length="4.47" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.52x1.97" vClass="passenger" length="4.52" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x2.04" vClass="passenger" length="4.55" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.56x1.91" vClass="passenger" length="4.56" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x1.96" vClass="passenger" length="4.57" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x2.10" vClass="passenger" length="4.57" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x1.85" vClass="passenger" length="4.59" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x2.04" vClass="passenger" length="4.61" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.63x2.10" vClass="passenger" length="4.63" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x2.08" vClass="passenger" length="4.66" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x1.93" vClass="passenger" length="4.67" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x2.02" vClass="passenger" length="4.67" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.05" vClass="passenger" length="4.68" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.89" vClass="passenger" length="4.69" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x1.82" vClass="passenger" length="4.71" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x1.85" vClass="passenger" length="4.71" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.72x2.06" vClass="passenger" length="4.72" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.73x2.03" vClass="passenger" length="4.73" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.75x1.84" vClass="passenger" length="4.75" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x1.92" vClass="passenger" length="4.76" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x2.07" vClass="passenger" length="4.76" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.78x2.06" vClass="passenger" length="4.78" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.78x2.09" vClass="passenger" length="4.78" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.83" vClass="passenger" length="4.80" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.84" vClass="passenger" length="4.80" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x1.83" vClass="passenger" length="4.81" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x2.13" vClass="passenger" length="4.81" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.83x2.07" vClass="passenger" length="4.83" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.85x2.06" vClass="passenger" length="4.85" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x1.90" vClass="passenger" length="4.86" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x2.09" vClass="passenger" length="4.87" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.89x1.82" vClass="passenger" length="4.89" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.92x1.93" vClass="passenger" length="4.92" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x2.00" vClass="passenger" length="4.93" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.95x2.04" vClass="passenger" length="4.95" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.11" vClass="passenger" length="4.96" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.02x2.13" vClass="passenger" length="5.02" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x1.89" vClass="passenger" length="5.04" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x2.02" vClass="passenger" length="5.04" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x1.98" vClass="passenger" length="5.05" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.06x2.04" vClass="passenger" length="5.06" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.09x2.03" vClass="passenger" length="5.09" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x2.01" vClass="passenger" length="5.10" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x2.04" vClass="passenger" length="5.10" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.11" vClass="passenger" length="5.15" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x1.97" vClass="passenger" length="5.22" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x1.85" vClass="passenger" length="5.23" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x1.87" vClass="passenger" length="5.26" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.30x2.07" vClass="passenger" length="5.30" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x2.01" vClass="passenger" length="5.31" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x1.90" vClass="passenger" length="5.32" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.00" vClass="passenger" length="5.33" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.07" vClass="passenger" length="5.33" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.35x1.94" vClass="passenger" length="5.35" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x1.80" vClass="passenger" length="5.36" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.10" vClass="passenger" length="5.36" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.14" vClass="passenger" length="5.36" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x1.89" vClass="passenger" length="5.38" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.40x1.81" vClass="passenger" length="5.40" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.40x2.42" vClass="passenger" length="6.40" width="2.42" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.68x2.43" vClass="passenger" length="6.68" width="2.43" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.40x2.55" vClass="passenger" length="7.40" width="2.55" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.37x2.60" vClass="passenger" length="9.37" width="2.60" minGap="0.5" guiShape="passenger"/>
    <vehicle id="8" type="veh_passenger_4.26x2.15" depart="0.0" departLane="0" departPos="13.07" departSpeed="6.79">
        <route edges="189"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="103" type="veh_passenger_4.67x2.02" depart="0.0" departLane="0" departPos="52.04" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="216" type="veh_passenger_4.85x2.06" depart="0.0" departLane="0" departPos="64.98" departSpeed="13.58">
        <route edges="190 216 185"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="336" type="veh_passenger_5.36x1.80" depart="0.0" departLane="0" departPos="44.63" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="349" type="veh_passenger_5.33x2.07" depart="0.0" departLane="0" departPos="26.30" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="368" type="veh_passenger_4.28x1.88" depart="0.0" departLane="0" departPos="25.77" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="439" type="veh_passenger_4.37x1.81" depart="0.0" departLane="0" departPos="58.72" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="473" type="veh_passenger_4.14x2.03" depart="0.0" departLane="0" departPos="50.26" departSpeed="20.49">
        <route edges="192 188"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="477" type="veh_passenger_4.56x1.91" depart="0.0" departLane="0" departPos="90.15" departSpeed="7.47">
        <route edges="195 189"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="544" type="veh_passenger_4.25x1.87" depart="0.0" departLane="0" departPos="29.00" departSpeed="11.18">
        <route edges="204"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="553" type="veh_passenger_5.30x2.07" depart="0.0" departLane="0" departPos="8.25" departSpeed="14.26">
        <route edges="184 201"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="561" type="veh_passenger_5.31x2.01" depart="0.0" departLane="0" departPos="70.02" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="602" type="veh_passenger_4.15x1.86" depart="0.0" departLane="0" departPos="56.69" departSpeed="20.98">
        <route edges="180 192 188"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="680" type="veh_passenger_5.26x1.87" depart="0.0" departLane="0" departPos="7.47" departSpeed="21.16">
        <route edges="187"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="811" type="cyc_bicycle_1.89x0.88" depart="0.0" departLane="0" departPos="70.53" departSpeed="5.56">
        <route edges="183"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="959" type="veh_passenger_5.22x1.97" depart="0.0" departLane="0" departPos="57.60" departSpeed="15.57">
        <route edges="185"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="1014" type="veh_passenger_5.10x2.04" depart="0.0" departLane="0" departPos="13.90" departSpeed="22.35">
        <route edges="207 182"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="1017" type="veh_passenger_4.55x2.04" depart="0.0" departLane="0" departPos="69.43" departSpeed="12.46">
        <route edges="187 210"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="1124" type="veh_passenger_4.27x2.05" depart="0.0" departLane="0" departPos="64.88" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="1228" type="veh_passenger_4.57x1.96" depart="0.0" departLane="0" departPos="69.89" departSpeed="3.92">
        <route edges="204"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="1450" type="veh_passenger_5.02x2.13" depart="0.0" departLane="0" departPos="52.93" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="1494" type="veh_passenger_5.06x2.04" depart="0.0" departLane="0" departPos="19.66" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="1537" type="veh_passenger_4.76x2.07" depart="0.0" departLane="0" departPos="61.33" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="1553" type="veh_passenger_4.57x2.10" depart="0.0" departLane="0" departPos="49.14" departSpeed="22.35">
        <route edges="188"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="1590" type="veh_passenger_4.95x2.04" depart="0.0" departLane="0" departPos="46.79" departSpeed="0.00">
        <route edges="198"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="1607" type="veh_passenger_4.71x1.82" depart="0.0" departLane="0" departPos="12.29" departSpeed="22.35">
        <route edges="186 207 182"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="1633" type="veh_passenger_4.14x1.97" depart="0.0" departLane="0" departPos="57.18" departSpeed="20.92">
        <route edges="207 182"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="1690" type="veh_passenger_5.09x2.03" depart="0.0" departLane="0" departPos="9.73" departSpeed="12.74">
        <route edges="201"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="1754" type="veh_passenger_4.89x1.82" depart="0.0" departLane="0" departPos="33.93" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="1788" type="veh_passenger_5.05x1.98" depart="0.0" departLane="0" departPos="30.72" departSpeed="14.21">
        <route edges="184 201"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="1946" type="veh_passenger_5.04x1.89" depart="0.0" departLane="0" departPos="8.09" departSpeed="14.72">
        <route edges="190 216"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="2076" type="veh_passenger_4.87x2.09" depart="0.0" departLane="0" departPos="47.00" departSpeed="5.67">
        <route edges="183"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="2114" type="veh_passenger_4.24x2.03" depart="0.0" departLane="0" departPos="12.36" departSpeed="11.18">
        <route edges="213"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="2220" type="veh_passenger_4.43x2.02" depart="0.0" departLane="0" departPos="17.99" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="2255" type="veh_passenger_4.73x2.03" depart="0.0" departLane="0" departPos="17.24" departSpeed="14.12">
        <route edges="195 189"/>
        <param key="womd_track_index" value="46"/>
    </vehicle>
    <vehicle id="2259" type="veh_passenger_4.26x1.88" depart="0.0" departLane="0" departPos="31.44" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="47"/>
    </vehicle>
    <vehicle id="2318" type="veh_passenger_4.76x1.92" depart="0.0" departLane="0" departPos="28.01" departSpeed="6.21">
        <route edges="189"/>
        <param key="womd_track_index" value="48"/>
    </vehicle>
    <vehicle id="2382" type="veh_passenger_4.11x1.98" depart="0.0" departLane="0" departPos="66.86" departSpeed="0.00">
        <route edges="198 185"/>
        <param key="womd_track_index" value="50"/>
    </vehicle>
    <vehicle id="2562" type="cyc_bicycle_1.74x0.85" depart="0.0" departLane="0" departPos="55.35" departSpeed="6.25">
        <route edges="201 191"/>
        <param key="womd_track_index" value="52"/>
    </vehicle>
    <vehicle id="2613" type="veh_passenger_5.33x2.00" depart="0.0" departLane="0" departPos="39.30" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="53"/>
    </vehicle>
    <vehicle id="2617" type="veh_passenger_5.04x2.02" depart="0.0" departLane="0" departPos="74.40" departSpeed="0.00">
        <route edges="198 185"/>
        <param key="womd_track_index" value="54"/>
    </vehicle>
    <vehicle id="2651" type="veh_passenger_4.63x2.10" depart="0.0" departLane="0" departPos="70.72" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="56"/>
    </vehicle>
    <vehicle id="2780" type="veh_passenger_4.86x1.90" depart="0.0" departLane="0" departPos="53.43" departSpeed="15.00">
        <route edges="184 204"/>
        <param key="womd_track_index" value="57"/>
    </vehicle>
    <vehicle id="2834" type="veh_passenger_4.10x2.06" depart="0.0" departLane="0" departPos="54.60" departSpeed="17.77">
        <route edges="181 198"/>
        <param key="womd_track_index" value="58"/>
    </vehicle>
    <vehicle id="2911" type="cyc_bicycle_1.61x0.79" depart="0.0" departLane="0" departPos="57.09" departSpeed="6.36">
        <route edges="210 183"/>
        <param key="womd_track_index" value="60"/>
    </vehicle>
    <vehicle id="2977" type="veh_passenger_4.13x1.97" depart="0.0" departLane="0" departPos="60.25" departSpeed="0.00">
        <route edges="198 185"/>
        <param key="womd_track_index" value="61"/>
    </vehicle>
    <vehicle id="3056" type="veh_passenger_4.44x1.95" depart="0.0" departLane="0" departPos="13.98" departSpeed="22.35">
        <route edges="188"/>
        <param key="womd_track_index" value="63"/>
    </vehicle>
    <vehicle id="3078" type="veh_passenger_4.41x1.81" depart="0.0" departLane="0" departPos="41.66" departSpeed="5.68">
        <route edges="189"/>
        <param key="womd_track_index" value="64"/>
    </vehicle>
    <vehicle id="3161" type="veh_passenger_5.10x2.01" depart="0.0" departLane="0" departPos="60.46" departSpeed="5.60">
        <route edges="183"/>
        <param key="womd_track_index" value="66"/>
    </vehicle>
    <vehicle id="3184" type="veh_passenger_7.40x2.55" depart="0.0" departLane="0" departPos="38.75" departSpeed="10.26">
        <route edges="219"/>
        <param key="womd_track_index" value="67"/>
    </vehicle>
    <vehicle id="3195" type="veh_passenger_4.33x2.07" depart="0.0" departLane="0" departPos="23.45" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="68"/>
    </vehicle>
    <vehicle id="3235" type="veh_passenger_5.38x1.89" depart="0.0" departLane="0" departPos="41.29" departSpeed="7.74">
        <route edges="201"/>
        <param key="womd_track_index" value="69"/>
    </vehicle>
    <vehicle id="3362" type="veh_passenger_9.37x2.60" depart="0.0" departLane="0" departPos="14.79" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="71"/>
    </vehicle>
    <vehicle id="3364" type="veh_passenger_4.80x1.84" depart="0.0" departLane="0" departPos="32.27" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="72"/>
    </vehicle>
    <vehicle id="3396" type="veh_passenger_4.78x2.09" depart="0.0" departLane="0" departPos="2.68" departSpeed="15.65">
        <route edges="185"/>
        <param key="womd_track_index" value="73"/>
    </vehicle>
    <vehicle id="3407" type="veh_passenger_6.68x2.43" depart="0.0" departLane="0" departPos="69.31" departSpeed="9.72">
        <route edges="195 189"/>
        <param key="womd_track_index" value="74"/>
    </vehicle>
    <vehicle id="3446" type="veh_passenger_4.96x2.11" depart="0.0" departLane="0" departPos="55.71" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="75"/>
    </vehicle>
    <vehicle id="3502" type="cyc_bicycle_1.83x0.62" depart="0.0" departLane="0" departPos="51.80" departSpeed="5.71">
        <route edges="189"/>
        <param key="womd_track_index" value="76"/>
    </vehicle>
    <vehicle id="3514" type="veh_passenger_4.59x1.85" depart="0.0" departLane="0" departPos="33.44" departSpeed="5.90">
        <route edges="183"/>
        <param key="womd_track_index" value="77"/>
    </vehicle>
    <vehicle id="3574" type="veh_passenger_4.30x1.80" depart="0.0" departLane="0" departPos="45.92" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="78"/>
    </vehicle>
    <vehicle id="3727" type="veh_passenger_5.32x1.90" depart="0.0" departLane="0" departPos="42.03" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="79"/>
    </vehicle>
    <vehicle id="3847" type="veh_passenger_5.35x1.94" depart="0.0" departLane="0" departPos="47.23" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="81"/>
    </vehicle>
    <vehicle id="3901" type="veh_passenger_4.71x1.85" depart="0.0" departLane="0" departPos="20.73" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="82"/>
    </vehicle>
    <vehicle id="3905" type="veh_passenger_4.31x2.05" depart="0.0" departLane="0" departPos="45.16" departSpeed="19.86">
        <route edges="182"/>
        <param key="womd_track_index" value="83"/>
    </vehicle>
    <vehicle id="3912" type="veh_passenger_4.22x1.94" depart="0.0" departLane="0" departPos="72.67" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="84"/>
    </vehicle>
    <vehicle id="3993" type="veh_passenger_4.40x1.87" depart="0.0" departLane="0" departPos="39.34" departSpeed="0.00">
        <route edges="198"/>
        <param key="womd_track_index" value="86"/>
    </vehicle>
    <vehicle id="4003" type="veh_passenger_4.32x1.82" depart="0.0" departLane="0" departPos="53.61" departSpeed="0.00">
        <route edges="198"/>
        <param key="womd_track_index" value="87"/>
    </vehicle>
    <vehicle id="4013" type="veh_passenger_5.36x2.10" depart="0.0" departLane="0" departPos="13.30" departSpeed="0.00">
        <route edges="189"/>
        <param key="womd_track_index" value="88"/>
    </vehicle>
    <vehicle id="4071" type="veh_passenger_4.81x2.13" depart="0.0" departLane="0" departPos="44.85" departSpeed="7.11">
        <route edges="210"/>
        <param key="womd_track_index" value="90"/>
    </vehicle>
    <vehicle id="4078" type="veh_passenger_4.92x1.93" depart="0.0" departLane="0" departPos="66.59" departSpeed="20.55">
        <route edges="186 207 182"/>
        <param key="womd_track_index" value="91"/>
    </vehicle>
    <vehicle id="4156" type="veh_passenger_4.33x1.97" depart="0.0" departLane="0" departPos="36.53" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="92"/>
    </vehicle>
    <vehicle id="4159" type="veh_passenger_5.15x2.11" depart="0.0" departLane="0" departPos="11.83" departSpeed="9.22">
        <route edges="183"/>
        <param key="womd_track_index" value="93"/>
    </vehicle>
    <vehicle id="4263" type="veh_passenger_4.29x2.06" depart="0.0" departLane="0" departPos="11.50" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="94"/>
    </vehicle>
    <vehicle id="4289" type="veh_passenger_4.14x1.91" depart="0.0" departLane="0" departPos="14.21" departSpeed="11.18">
        <route edges="219"/>
        <param key="womd_track_index" value="95"/>
    </vehicle>
    <vehicle id="4548" type="veh_passenger_4.52x1.97" depart="0.0" departLane="0" departPos="91.91" departSpeed="19.22">
        <route edges="207 182"/>
        <param key="womd_track_index" value="96"/>
    </vehicle>
    <vehicle id="4778" type="veh_passenger_4.78x2.06" depart="0.0" departLane="0" departPos="35.52" departSpeed="16.96">
        <route edges="181 195"/>
        <param key="womd_track_index" value="97"/>
    </vehicle>
    <vehicle id="4940" type="veh_passenger_5.40x1.81" depart="0.0" departLane="0" departPos="28.97" departSpeed="0.00">
        <route edges="183"/>
        <param key="womd_track_index" value="100"/>
    </vehicle>
    <vehicle id="4962" type="veh_passenger_4.61x2.04" depart="0.0" departLane="0" departPos="47.17" departSpeed="10.81">
        <route edges="195 189"/>
        <param key="womd_track_index" value="102"/>
    </vehicle>
    <vehicle id="3797" type="veh_passenger_4.47x2.10" depart="0.6" departLane="0" departPos="4.58" departSpeed="22.35">
        <route edges="186 207 182"/>
        <param key="womd_track_index" value="80"/>
    </vehicle>
    <vehicle id="1387" type="veh_passenger_5.26x1.87" depart="0.9" departLane="0" departPos="26.52" departSpeed="21.12">
        <route edges="187 210"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="797" type="veh_passenger_4.66x2.08" depart="1.4" departLane="0" departPos="4.75" departSpeed="21.44">
        <route edges="187 210"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="4796" type="veh_passenger_4.32x1.98" depart="1.4" departLane="0" departPos="4.42" departSpeed="22.35">
        <route edges="180 192 188"/>
        <param key="womd_track_index" value="98"/>
    </vehicle>
    <vehicle id="356" type="veh_passenger_4.72x2.06" depart="2.1" departLane="0" departPos="4.82" departSpeed="20.56">
        <route edges="181 195"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="961" type="veh_passenger_4.81x1.83" depart="2.1" departLane="0" departPos="4.91" departSpeed="15.65">
        <route edges="184 204"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="2869" type="veh_passenger_4.67x1.93" depart="2.9" departLane="0" departPos="4.77" departSpeed="22.35">
        <route edges="186 207"/>
        <param key="womd_track_index" value="59"/>
    </vehicle>
    <vehicle id="1413" type="veh_passenger_4.10x2.09" depart="3.4" departLane="0" departPos="4.20" departSpeed="17.30">
        <route edges="180 192"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="2629" type="veh_passenger_5.36x2.14" depart="3.5" departLane="0" departPos="5.46" departSpeed="15.19">
        <route edges="184 204"/>
        <param key="womd_track_index" value="55"/>
    </vehicle>
    <vehicle id="4798" type="veh_passenger_4.83x2.07" depart="3.7" departLane="0" departPos="4.93" departSpeed="13.67">
        <route edges="190 216"/>
        <param key="womd_track_index" value="99"/>
    </vehicle>
    <vehicle id="3001" type="veh_passenger_4.93x2.00" depart="3.9" departLane="0" departPos="5.02" departSpeed="21.46">
        <route edges="187 210"/>
        <param key="womd_track_index" value="62"/>
    </vehicle>
    <vehicle id="3128" type="veh_passenger_4.75x1.84" depart="4.3" departLane="0" departPos="4.85" departSpeed="22.35">
        <route edges="181 198"/>
        <param key="womd_track_index" value="65"/>
    </vehicle>
    <vehicle id="518" type="veh_passenger_4.30x2.06" depart="4.4" departLane="0" departPos="4.40" departSpeed="17.50">
        <route edges="187"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2455" type="veh_passenger_4.68x2.05" depart="4.8" departLane="0" departPos="4.78" departSpeed="22.35">
        <route edges="186 207"/>
        <param key="womd_track_index" value="51"/>
    </vehicle>
    <vehicle id="3257" type="veh_passenger_4.46x1.81" depart="5.1" departLane="0" departPos="4.56" departSpeed="20.64">
        <route edges="181"/>
        <param key="womd_track_index" value="70"/>
    </vehicle>
    <vehicle id="1839" type="veh_passenger_4.21x1.89" depart="5.8" departLane="0" departPos="4.31" departSpeed="15.65">
        <route edges="184"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="3982" type="veh_passenger_4.31x1.91" depart="6.8" departLane="0" departPos="4.41" departSpeed="15.65">
        <route edges="190"/>
        <param key="womd_track_index" value="85"/>
    </vehicle>
    <vehicle id="4959" type="veh_passenger_6.40x2.42" depart="7.1" departLane="0" departPos="6.50" departSpeed="22.35">
        <route edges="180"/>
        <param key="womd_track_index" value="101"/>
    </vehicle>
    <vehicle id="844" type="veh_passenger_4.80x1.83" depart="7.2" departLane="0" departPos="4.90" departSpeed="14.66">
        <route edges="184"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="2336" type="veh_passenger_4.81x2.13" depart="7.6" departLane="0" departPos="3.05" departSpeed="6.41">
        <route edges="183"/>
        <param key="womd_track_index" value="49"/>
    </vehicle>
    <vehicle id="1373" type="veh_passenger_4.67x1.93" depart="7.9" departLane="0" departPos="51.54" departSpeed="22.35">
        <route edges="207"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="1734" type="veh_passenger_4.21x1.89" depart="8.2" departLane="0" departPos="40.73" departSpeed="13.76">
        <route edges="184"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="1681" type="veh_passenger_4.69x1.89" depart="8.4" departLane="0" departPos="4.80" departSpeed="22.35">
        <route edges="186"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="621" type="veh_passenger_4.44x1.91" depart="8.7" departLane="0" departPos="4.54" departSpeed="20.71">
        <route edges="181"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="4065" type="veh_passenger_5.23x1.85" depart="8.7" departLane="0" departPos="5.33" departSpeed="18.26">
        <route edges="180"/>
        <param key="womd_track_index" value="89"/>
    </vehicle>
</routes>
