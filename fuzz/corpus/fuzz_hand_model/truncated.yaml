# THE First Hand (A. Serio, thesis ch. 1): five tendon-driven fingers, 20 joints, 16 actuated
# DoF (thumb 4, index 3, medium 2, ring 3, little 4). Format: docs/kinematics.md.
#
# Where the values come from
# - DH structure (a/alpha/d/theta signs): thesis tables 1.1-1.5, standard (distal) DH.
# - Lengths: the thesis gives none. Phalanx lengths are Buchholz, Armstrong & Goldstein,
#   "Anthropometric data for describing the kinematics of the human hand", Ergonomics
#   35(3):261-273, 1992, segment length / hand length (thumb PP 0.196, DP 0.158, MC 0.251;
#   index PP 0.265, MP 0.143, DP 0.097; middle 0.277, 0.170, 0.108; ring 0.259, 0.165,
#   0.107; little 0.206, 0.117, 0.093) times a hand length of 190 mm (adult male, about
#   the 50th percentile). The 5 mm Cardan offset and the 10 mm palm-arch offsets (a1, d1 of
#   tables 1.1 and 1.5) are design values of this model, not measured on the prototype.
# - MCP positions on the palm: palm breadth 85 mm (0.45 of hand length, Buchholz et al.),
#   fingers spaced along it; palm frame P at the palm centre, y towards the fingers, z out of
#   the palm (the side that grasps), x towards the thumb. Each base is chosen so that at
#   q = 0 the finger points along +y and positive flexion curls it towards +z.
# - Ranges (ch. 1.2): flexion about 90 deg, abduction about 40 deg (+-20), palm arch about
#   30 deg. The thumb's second joint is given 0..70 deg and its proximal flexion 0..95 deg
#   because the grasp configuration (1.36) uses 60 deg (1.0472 rad) and 1.5708 rad (a hair
#   above 90 deg) there.
# - Coupling k = 2/3 between the distal and the intermediate phalanx (q_DIP = k q_PIP): the
#   classic human ratio of Rijpkema & Girard, "Computer animation of knowledge-based human
#   grasping", SIGGRAPH 1991. The thesis names k but gives no value.
# - Tendons: routing points 4 mm off the link axis and 6 mm from the joint centre
#   (a1 = a2 = 4 mm, b1 = b2 = 6 mm, fig. 1.5b), joint radius R' = 6 mm (abduction) and 8 mm
#   (palm arch), servo pulley R_m = 5 mm: design values sized so that every DoF's full
#   range needs less than the servo's 180 deg. Servo offsets: 0.1 rad of pre-tension for
#   flexion, mid-travel for the symmetric abductions.
# - Servo: HITEC HS-645MG datasheet as quoted in ch. 1.2.4: 180 deg travel, 60 deg/s.
name: THE First Hand
servo:
  model: HITEC HS-645MG
  range_deg: 180
  speed_deg_per_s: 60

fingers:
  - name: thumb
    base: {position_m: [0.025, -0.030, 0.0], rpy_deg: [180, 90, 30]}
    dh:   # table 1.1
      - {a_m: -0.010, al