# The PISA/IIT SoftHand (A. Serio, thesis ch. 2.2-2.3, fig. 2.7; M. G. Catalano, G. Grioli,
# E. Farnioli, A. Serio, C. Piazza, A. Bicchi, "Adaptive synergies for the design and control
# of the Pisa/IIT SoftHand", Int. J. Robotics Research 33(5):768-782, 2014). Format:
# docs/kinematics.md (fingers) and docs/grasp.md (the `softhand` block). Loaded by
# kinematics::loadHandModel (fingers) and grasp::loadSoftHand (everything).
#
# Where the values come from
# - Structure (thesis 2.2, fig. 2.7; Catalano et al. 2014 sec. 4): 19 joints. Each long
#   finger: an abduction revolute joint and three rolling Hillberry joints (MCP, PIP, DIP
#   flexion); the thumb: a revolute joint (rotation about its own axis, "rotated of 90 deg
#   about its axis and perpendicular to the palm", thesis 2.2.3) and two rolling joints
#   (MCP, IP). 4*4 + 3 = 19.
# - Each rolling joint is two cylinders of radius rho rolling on each other (fig. 2.3):
#   kinematically two revolute joints at the cylinder centres, 2*rho apart, turning by equal
#   angles theta/2 each (the geared rolling profile enforces it). In this file a rolling joint
#   is a pair of DH rows joined by a link a = 2*rho, and the `synergy` (coupling) column of
#   the finger gives both rows 0.5 of the joint angle theta. So the hand's 19 "DoF" of
#   loadHandModel are the 19 joint angles; its 33 DH rows are the kinematic chain.
# - rho = 5 mm: chosen (the thesis gives no joint dimension; Catalano et al. show joints of
#   finger size, the pulleys inside them are 6-8 mm, thesis 2.2.2 item 6).
# - Phalanx lengths: the thesis and the paper give none. "Human-sized" (Catalano et al.):
#   Buchholz, Armstrong & Goldstein, Ergonomics 35(3):261-273, 1992, segment length / hand
#   length times a 190 mm hand, as in the_first_hand.yaml (index 50.4/27.2/18.4 mm, middle
#   52.6/32.3/20.5, ring 49.2/31.4/20.3, little 39.1/22.2/17.7, thumb PP 37.2, DP 30.0). The
#   length of a phalanx is measured between the first cylinder centres of its two joints, so
#   the DH row after a pair carries (length - 2*rho).
# - MCP positions on the palm: those of the_first_hand.yaml (palm breadth 85 mm, Buchholz).
#   Palm frame P: y towards the fingers, z out of the palm (the grasping side), x towards the
#   thumb. At q = 0 every long finger points along +y and flexion curls it towards +z. The
#   thumb base is on the radial side (x = 45 mm) 40 mm proximal of the palm centre, pointing
#   along +z ("perpendicular to the palm"), flexing towards +y; its first joint turns it
#   about its own axis towards the ulnar side (opposition). 10 mm thumb CMC module: chosen.
# - Joint ranges: flexion 0-90 deg (thesis 2.2.1: the rolling joint allows about 180 deg, the
#   hand needs about 90 deg), abduction +-15 deg and thumb rotation 0-60 deg: chosen.
name: PISA/IIT SoftHand
servo:   # the 516:1 12 V DC gear motor of thesis 2.3 (the motor itself: softhand.motor)
  model: 516:1 12 V DC gear motor with HEDS 5540 encoder
  range_deg: 360          # output travel available (one turn of the tendon spool): chosen
  speed_deg_per_s: 177.5  # no-load output speed of softhand.motor: (12 V / k_e) / 516

fingers:
  - name: thumb
    base: {position_m: [0.045, -0.040, 0.0], rpy_deg: [0, 0, 90]}
    dh:
      - {a_m: 0.0, alpha_deg: -90, d_m: 0.010, theta_offset_deg: 0}     # rotation (revolute)
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: -90}     # MCP rolling, half 1
      - {a_m: 0.0272, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}      # MCP rolling, half 2
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}       # IP rolling, half 1
      - {a_m: 0.0200, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}      # IP rolling, half 2
    joint_limits_deg: [[0, 60], [0, 45], [0, 45], [0, 45], [0, 45]]
    synergy: [[1, 0, 0], [0, 0.5, 0], [0, 0.5, 0], [0, 0, 0.5], [0, 0, 0.5]]   # equal-angle pairs
    dof_limits_deg: [[0, 60], [0, 90], [0, 90]]

  - name: index
    base: {position_m: [0.028, 0.045, 0.0], rpy_deg: [180, 0, 90]}
    dh:
      - {a_m: 0.0, alpha_deg: -90, d_m: 0.0, theta_offset_deg: 0}       # abduction (revolute)
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}       # MCP rolling, half 1
      - {a_m: 0.0404, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}      # MCP rolling, half 2
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}       # PIP rolling, half 1
      - {a_m: 0.0172, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}      # PIP rolling, half 2
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}       # DIP rolling, half 1
      - {a_m: 0.0084, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}      # DIP rolling, half 2
    joint_limits_deg: [[-15, 15], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45]]
    synergy: [[1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0.5, 0, 0], [0, 0, 0.5, 0], [0, 0, 0.5, 0], [0, 0, 0, 0.5], [0, 0, 0, 0.5]]
    dof_limits_deg: [[-15, 15], [0, 90], [0, 90], [0, 90]]

  - name: middle
    base: {position_m: [0.009, 0.048, 0.0], rpy_deg: [180, 0, 90]}
    dh:
      - {a_m: 0.0, alpha_deg: -90, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0426, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0223, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0105, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
    joint_limits_deg: [[-15, 15], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45]]
    synergy: [[1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0.5, 0, 0], [0, 0, 0.5, 0], [0, 0, 0.5, 0], [0, 0, 0, 0.5], [0, 0, 0, 0.5]]
    dof_limits_deg: [[-15, 15], [0, 90], [0, 90], [0, 90]]

  - name: ring
    base: {position_m: [-0.010, 0.045, 0.0], rpy_deg: [180, 0, 90]}
    dh:
      - {a_m: 0.0, alpha_deg: -90, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0392, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0214, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0103, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
    joint_limits_deg: [[-15, 15], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45]]
    synergy: [[1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0.5, 0, 0], [0, 0, 0.5, 0], [0, 0, 0.5, 0], [0, 0, 0, 0.5], [0, 0, 0, 0.5]]
    dof_limits_deg: [[-15, 15], [0, 90], [0, 90], [0, 90]]

  - name: little
    base: {position_m: [-0.028, 0.040, 0.0], rpy_deg: [180, 0, 90]}
    dh:
      - {a_m: 0.0, alpha_deg: -90, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0291, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0122, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.010, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
      - {a_m: 0.0077, alpha_deg: 0, d_m: 0.0, theta_offset_deg: 0}
    joint_limits_deg: [[-15, 15], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45], [0, 45]]
    synergy: [[1, 0, 0, 0], [0, 0.5, 0, 0], [0, 0.5, 0, 0], [0, 0, 0.5, 0], [0, 0, 0.5, 0], [0, 0, 0, 0.5], [0, 0, 0, 0.5]]
    dof_limits_deg: [[-15, 15], [0, 90], [0, 90], [0, 90]]

# The adaptive synergy, the actuation and the contact model (grasp::loadSoftHand). Every
# per-joint list is in the hand's joint order: thumb (rotation, MCP, IP), then index, middle,
# ring, little (abduction, MCP, PIP, DIP) - 19 entries.
softhand:
  # First postural synergy (Santello, Flanders & Soechting, J. Neurosci. 18(23):10105-10115,
  # 1998, thesis ref. [20]): its shape as the closed pose it reaches. Santello's first PC
  # mostly flexes MCP and PIP of all long fingers together with the thumb's rotation and
  # flexion; these angles follow that shape qualitatively (our choice: the paper gives
  # loadings on its own joint set, not angles of this hand). Abductions do not move.
  first_synergy_closed_pose_deg: [30, 60, 60,
                                  0, 80, 90, 60,  0, 80, 90, 60,  0, 80, 90, 60,  0, 80, 90, 60]
  # Adaptive synergy R of (2.19): one tendon through every joint. For a rolling joint the
  # tendon wraps radius r on each of the two half joints (theta/2 each), so R_i = r_i (m per
  # rad of the joint angle). Radii 6-8 mm ("pulleys ... 8 mm to 6 mm, with a wrapping
  # radius of about 7 mm", thesis 2.2.2 item 6; mean 6.9 mm here), chosen larger where the
  # synergy needs more torque. Abductions: the tendon crosses the joint axis (R = 0, "zero
  # transmitted torque can be achieved by adequate tendon routing", thesis 2.2.1 item 1).
  pulley_radius_mm: [6, 7, 6,
                     0, 8, 7, 6,  0, 8, 7, 6,  0, 8, 7, 6,  0, 8, 7, 6]
  # Ka of (2.19) from the elastic bands (thesis 2.2.1-2.2.2: "joint elasticity is determined
  # by the bias of the elastic band from the (moving) contact point"): Ka_i = k_band b_i^2.
  # k_band = 4000 N/m (a pretensioned elastic cord of about 4 N/mm: chosen). The biases b_i
  # are chosen so that the free hand closes along the first synergy (2.33): with
  # Ka_i = R_i T_full / q_closed_i the free closure q = Ka^-1 R^T T is the synergy's pose at
  # the tendon tension T_full = 20 N (chosen), i.e. b_i = sqrt(R_i T_full / (q_closed_i k_band)).
  # Abduction bands: b = 4 mm (chosen).
  band_stiffness_N_per_m: 4000
  band_bias_mm: [7.5694, 5.7812, 5.3524,
                 4, 5.3524, 4.7203, 5.3524,  4, 5.3524, 4.7203, 5.3524,
                 4, 5.3524, 4.7203, 5.3524,  4, 5.3524, 4.7203, 5.3524]
  # The tendon spool on the gearbox output: 10 mm radius, chosen (not in the thesis).
  spool_radius_mm: 10
  # The tendon's own elasticity in series with the hand (a braided UHMWPE line of about
  # 0.5 mm^2, EA of order 10-20 kN, routed about 1 m through the five digits): chosen. It
  # keeps the tendon finite when every joint it crosses is blocked by a contact or a limit.
  tendon_stiffness_N_per_m: 15000
  # Motor (thesis 2.3: "516:1 12 V DC gear motor, HEDS 5540 digital encoder (1024 counts per
  # turn)"). The thesis names no motor; the electrical and inertial values are those of a
  # small 12 V brushed DC motor (order of magnitude of 16-20 mm precious-metal-brush motor
  # datasheets, e.g. Faulhaber 2224 12 SR / Maxon A-max 16): chosen, not measured.
  motor:
    supply_V: 12
    resistance_ohm: 15
    torque_constant_Nm_per_A: 0.0075   # = back-emf constant in V s/rad
    rotor_inertia_kg_m2: 1.0e-7        # rotor + encoder disk
    viscous_friction_Nm_s_per_rad: 1.0e-6
    gear_ratio: 516                    # thesis 2.3
    gear_efficiency: 0.6               # typical of a 3-4 stage spur/planetary gearbox: chosen
    encoder_counts_per_rev: 1024       # thesis 2.3 (HEDS 5540 on the motor shaft)
    # The driver's current limit, which sets the largest tendon tension (k_t i N eta / r_spool
    # = 43.1 N): the one value here fitted to the thesis, so that the cylinder's palm force
    # at 100 % closure is the middle of the measured 25-28 N (docs/grasp.md). The disk's
    # holding torque is then a prediction.
    current_limit_A: 0.1856
  # Discrete PID on the motor position (thesis 2.3: "a PID control implemented on the motor
  # position"); gains are ours (the thesis gives none), tuned for a fast non-oscillating step.
  controller:
    kp_V_per_rad: 0.2         # per rad of motor-shaft angle
    ki_V_per_rad_s: 1.0
    kd_V_s_per_rad: 0.002     # closed-loop poles about -8.7, -20, -29 1/s (all real)
    period_s: 0.001           # 1 kHz loop
  # Contacts (the glove of thesis 2.3: "an off-the-shelf rubber working glove to supply good
  # contact friction"): friction coefficient of rubber on the test objects and the contact
  # stiffness of the glove's rubber layer, both chosen. Links are capsules of the given
  # radius around the kinematic chain (half a finger thickness: chosen).
  friction_coefficient: 1.0
  contact_stiffness_N_per_m: 5000
  link_radius_mm: 9
