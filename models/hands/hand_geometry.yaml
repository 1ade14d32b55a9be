# Shapes and masses of the YAML (DH) hands as kinematic trees: what `bioaware kinematics
# export` writes into URDF/MJCF (visual and collision capsules, inertials) and what the MuJoCo
# scenes of `bioaware grasp simulate` collide and move. Read by kinematics::loadHandGeometry,
# keyed by the hand file's stem; `default` for any other hand. Format: docs/kinematics.md.
#
# - Phalanges: capsules of radius link_radius_mm along each link's spine (from its joint to the
#   next joint), the way grasp::graspObject sees the SoftHand's links.
# - Masses: the capsules and the palm box filled with ABS, 1040 kg/m^3 (a typical datasheet
#   density of 3D-printing ABS, 1.03-1.07 g/cm^3; both hands are printed prototypes): chosen.
#   It gives a SoftHand of about 0.4 kg without motor and electronics.
# - Palm: a box in the palm frame P (x towards the thumb, y towards the fingers, z out of the
#   grasping side), its grasping face at z = link radius, the plane the quasi-static SoftHand
#   grasps rest the cylinder on (docs/grasp.md), and spanning the finger bases: chosen.
density_kg_per_m3: 1040

default:
  link_radius_mm: 9
  palm: {center_mm: [0, -5, -1], half_size_mm: [45, 50, 10]}

the_first_hand:
  # Half the thickness of a 190 mm hand's fingers (about 16 mm at the PIP, Buchholz et al.
  # 1992 scale): chosen.
  link_radius_mm: 8
  # Palm breadth 85 mm (0.45 of the hand length, Buchholz et al.), from the thumb base
  # (y = -30 mm) to the MCP row (y = 45-48 mm); 20 mm thick, grasping face at z = 8 mm.
  palm: {center_mm: [0, 7.5, -2], half_size_mm: [42.5, 42.5, 10]}

pisa_iit_softhand:
  # = softhand.link_radius_mm of pisa_iit_softhand.yaml (the quasi-static model's capsules).
  link_radius_mm: 9
  # From the thumb base (y = -40 mm) to the MCP row (y = 40-48 mm), across the finger bases
  # (x = -28 ... 45 mm); grasping face at z = 9 mm, 20 mm thick.
  palm: {center_mm: [5, 2.5, -1], half_size_mm: [47, 47.5, 10]}
