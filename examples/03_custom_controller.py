"""Your own controller: a function of the batched state returning thrust and body torques,
run at the control rate (here a PD hover at 10 m on the physical F450)."""

import numpy as np

import gustlab

scenario = gustlab.load_preset("f450").with_updates(
    {"initial": {"position_m": [0.0, 0.0, 10.0], "rotors_at_hover": True}, "wind": []})
sim = gustlab.Simulator(scenario, n=4)
mass = sim.model_info["mass_kg"]
inertia = np.diag(sim.model_info["inertia_B_kg_m2"])


def pd_hover(state):
    z, vz = state["p_W"][:, 2], state["v_W"][:, 2]
    thrust = mass * (9.81 + 2.0 * (10.0 - z) - 2.5 * vz)
    torque = -inertia * 20.0 * state["w_B"]
    return np.column_stack([thrust, torque])


result = sim.run(5.0, controller=pd_hover, command="wrench")
print("final altitudes:", np.round(sim.state["p_W"][:, 2], 3))
