# FORMAT EXAMPLE (gains NOT designed): how paper 000's helicopter-mode speed and height loops
# are written as a block diagram.
#   eq. (39): delta_cyc = -K_theta W_theta(s) dtheta - K_wz W_wz(s) omega_z + K_iVx int(V_x - V_x,cmd) dt
#   eq. (40): delta_coll = K_H W_H(s) dH
# with sensors (42), actuators (41), an integrator with clamping anti-windup, and K_H scheduled
# on airspeed by a 1-D table. Every gain below is a placeholder of the right sign/order of
# magnitude only: the tiltrotor autopilot must be designed from its linearization.
type: block_diagram
name: example_speed_height
rate: 100 Hz                       # assumed controller frame rate
commands:
  V_cmd: {value: 130 km/h, unit: m/s}
  H_cmd: {value: 100, unit: m}
blocks:
  # sensors, eq. (42)
  - {name: Vx_m, type: sensor, input: V_x, delay: 0.03 s, unit: m/s}
  - {name: th_m, type: sensor, input: theta, delay: 0.03 s, unit: deg}
  - {name: wz_m, type: sensor, input: omega_z, delay: 0.03 s, unit: deg/s}
  - {name: H_m, type: sensor, input: H, delay: 0.03 s, unit: m}
  # pitch reference: the attitude at the start (trim)
  - {name: th_ref, type: initial, input: theta, unit: deg}
  - {name: dth, type: sum, inputs: [th_m, th_ref], signs: "+-", unit: deg}
  # speed loop, eq. (39)
  - {name: eV, type: sum, inputs: [Vx_m, V_cmd], signs: "+-", unit: m/s}
  - {name: iV, type: integrator, input: eV, k: 0.05, min: -5, max: 5, unit: deg,
     anti_windup: {method: clamping, saturated: cyc_lim, unsaturated: cyc_raw}}
  - {name: p_th, type: gain, input: dth, k: 0.8, unit: deg}
  - {name: p_wz, type: gain, input: wz_m, k: 0.3, unit: deg}
  - {name: cyc_raw, type: sum, inputs: [p_th, p_wz, iV], signs: "--+", unit: deg}
  - {name: cyc_lim, type: saturation, input: cyc_raw, min: -10, max: 10, unit: deg}
  - {name: cyc, type: actuator, input: cyc_lim, min: -10, max: 10, rate_max: 40, unit: deg}
  # height loop, eq. (40): W_H(s) = (1 + 2 s)/(1 + 0.2 s) (lead for damping), K_H by airspeed
  - {name: dH, type: sum, inputs: [H_cmd, H_m], signs: "+-", unit: m}
  - {name: wH, type: transfer_function, input: dH, num: [2, 1], den: [0.2, 1], method: tustin, prewarp: 0.5 Hz}
  - {name: K_H, type: lookup1d, input: V, table: {x: [0, 30, 60], y: [0.5, 0.4, 0.3]}}
  - {name: coll_raw, type: product, inputs: [K_H, wH], unit: deg}
  - {name: coll_lim, type: saturation, input: coll_raw, min: -8, max: 8, unit: deg}
  - {name: coll, type: actuator, input: coll_lim, min: -8, max: 8, rate_max: 20, unit: deg}
outputs:
  - {input: cyclic_long, signal: cyc, unit: deg, add_initial: true}
  - {input: collective, signal: coll, unit: deg, add_initial: true}
log: [eV, iV, dH, K_H]
