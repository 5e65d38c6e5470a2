"""Write paper001_tmed_phev.json: paper 001's TMED diesel plug-in hybrid.

The engine is the built-in ADVISOR CI60 map scaled to 70 kW by the library
(pt_engine_scale_power: torque axes, full-load and drag curves and fuel rate
scaled together, same speeds and BSFC), written out in full because an engine
document has no scaling key. Run from the source tree with PT_LIBRARY set:

    PT_LIBRARY=build/lib/libpowertrain.so PYTHONPATH=bindings/python \\
        python3 examples/vehicles/make_paper001_tmed_phev.py
"""
import json
import os

import powertrain

ENGINE_POWER_W = 70000.0

here = os.path.dirname(os.path.abspath(__file__))
engine = json.loads(powertrain.Engine.builtin("engine_ci60_mercedes_1p7l").scale_power(ENGINE_POWER_W).to_json())
engine.pop("type", None)
engine["name"] = "CI60 (Mercedes 1.7 L) scaled to 70 kW"
engine["source"] = ("ADVISOR engine_ci60_mercedes_1p7l (built-in) scaled by pt_engine_scale_power to 70 kW, "
                    "examples/vehicles/make_paper001_tmed_phev.py")

doc = {
    "type": "powertrain",
    "name": "paper 001 TMED diesel PHEV",
    "description": "Paper 001's TMED plug-in hybrid: engine, engine clutch, motor on the transmission input, "
                   "6-speed transmission; Table I vehicle (the printed drag coefficient 3.3 is 0.33), 4 kWh battery",
    "architecture": "p2",
    "vehicle": {"mass_kg": 1400, "drag_coefficient": 0.33, "frontal_area_m2": 2.6, "wheel_radius_m": 0.33,
                "rolling_resistance_coefficient": 0.01,
                "mass_note": "Table I: 1400 kg including the motor and battery",
                "inertia_note": "no rotating-mass factor: engine, motor and gearbox inertias enter the operating point"},
    "engine": engine,
    "engine_note": "paper 001 Fig. 8-10 show a 65 kW diesel; 70 kW chosen (scaled CI60 map)",
    "motor": {"builtin": "motor_pm25_mannesmann_sachs", "torque_factor": 2.0},
    "motor_note": "paper 001 Fig. 14: a 60 kW motor; the ADVISOR PM25 map (25 kW continuous, 30 kW peak) with "
                  "torque x 2: 50 kW continuous, 60 kW peak, 307 N m, constant torque to about 2000 rpm (Fig. 11-12), "
                  "6000 rpm maximum",
    "battery": {"builtin": "battery_li7_saft", "modules_in_series": 30, "capacity_factor": 1.75,
                "soc_min": 0.2, "soc_max": 0.9},
    "battery_note": "4 kWh (paper 001 section IV): 30 Saft Li-ion modules of 3 cells (324 V nominal), capacity "
                    "x 1.75 (12.3 Ah at 25 C); usable window 0.2..0.9",
    "clutch": {"torque_capacity_nm": 400},
    "gearbox": {"ratios": [3.77, 2.06, 1.32, 0.98, 0.77, 0.64], "final_drive_ratio": 3.51,
                "efficiency": 0.97, "final_drive_efficiency": 0.98, "inertia_kg_m2": 0.05},
    "gearbox_note": "a 6-speed automatic transmission of our choice (ratios of a typical 6-speed for a mid-size car)",
    "accessories": {"electrical_w": 300},
    "engine_start_fuel_g": 0.3,
    "engine_start_fuel_note": "our choice: about 0.3 g of diesel per restart of a warm engine",
    "control": {"strategy": "cd_cs", "soc_target": 0.3, "soc_low": 0.25, "hev_motor_share": 0.0,
                "ev_speed_max_m_s": 8.33, "engine_on_power_w": 12000, "charge_power_w": 6000,
                "strategy_note": "paper 001's hybrid control unit: EV mode until the SOC limit (0.3) or until the "
                                 "demand exceeds the motor, then HEV mode; charge sustaining around 0.3"},
}
with open(os.path.join(here, "paper001_tmed_phev.json"), "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
