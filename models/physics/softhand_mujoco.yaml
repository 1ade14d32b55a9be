# The MuJoCo scene of the SoftHand trials of thesis ch. 2.3 (`bioaware grasp simulate`,
# `reproduce grasp`): what MuJoCo needs beyond the hand model (pisa_iit_softhand.yaml, whose
# motor, PID, gear, current limit, tendon stiffness, bands Ka and pulleys R are used as they
# are). Read by physics::loadSoftHandPhysics; format and reasons in docs/grasp.md
# ("The SoftHand in MuJoCo").
#
# Time
timestep_s: 0.0005            # MuJoCo step: twice per 1 kHz control period (chosen)
closure_duration_s: 12        # the closure loop runs this long before the grasp is read (the
                              # free hand closes in about 4.5 s; the stall is reached by 12 s:
                              # chosen from the step response, docs/grasp.md)
release_settle_s: 0.5         # after the placing weld is released, before forces are read
# Contacts: the rubber working glove (thesis 2.3: "to supply good contact friction").
# Friction: 1.0, dry rubber on a hard smooth solid. Glove materials of latex and synthetic
# rubber have the highest dry friction of the eight tested against glass by M. M. Mahmoud,
# "Frictional behavior of different glove materials sliding against glass sheet", J. Applied
# Sciences 16(10):491-495, 2016; engineering tables give 0.6-1.2 for rubber on dry hard
# surfaces. The same value as the quasi-static model (softhand.friction_coefficient), so the
# two models are compared at equal friction.
friction_coefficient: 1.0
# The glove's compliance as MuJoCo's soft contact: solref = (time constant, damping ratio),
# solimp = (d0, dwidth, width, midpoint, power) (MuJoCo's defaults are (0.02, 1) and
# (0.9, 0.95, 0.001, 0.5, 2)). A 5 ms time constant and a 2 mm transition width give a
# penetration of about a millimetre at grasp forces, the order of a glove's rubber layer
# squeezed (about 1 mm thick): chosen.
contact_solref: [0.005, 1.0]
contact_solimp: [0.9, 0.99, 0.002, 0.5, 2]
# Elliptic friction cones with impratio 10: MuJoCo's soft friction otherwise lets a held
# object creep under any torque (MuJoCo documentation, "impratio"); a stiffer friction
# constraint keeps static friction static below the cone's limit.
impratio: 10
# The palm's grasping face as a grid of pads (each a box): MuJoCo's convex collision gives one
# point per geom pair, so a single palm box would press a cylinder at one point. 6 x 6 pads of
# 2 mm depth on the palm box's face: chosen.
palm_pads: [6, 6]
palm_pad_depth_mm: 2
# Each rolling joint's halves are geared together (thesis 2.2.2 item 4): the equality that ties
# them (MuJoCo's soft constraint) with a 2 ms time constant (chosen, stiff against the bands).
coupling_solref: [0.002, 1.0]
# The joints' mechanical stops, as stiff as the gears (MuJoCo's default limit, (0.02, 1), lets a
# stop yield by degrees under the tendon's torque): chosen.
joint_limit_solref: [0.002, 1.0]
# Joint damping per DH joint: 0.02 N m s/rad, chosen. The thesis gives no joint friction; the
# rubber bands are lossy. With 0.002 (half-critical on a distal phalanx's band alone) the
# lightest phalanges ring against the tendon's 15 kN/m (about 0.7 N m/rad through R^2 at a
# joint, with 1 g cm^2 of inertia) at the 0.5 ms step and the tension chatters between 0 and
# 19 N while the free hand closes (docs/grasp.md); 0.02 makes that mode overdamped. It costs
# about 6 mN m per joint at the closing speed (0.3 rad/s) and nothing once the grasp is still.
joint_damping_Nms_per_rad: 0.02
# The test objects of fig. 2.8 carry an ATI Nano17 inside: their density is not given. ABS
# (1040 kg/m^3, as the hand's links): chosen; without gravity it only sets their inertia.
object_density_kg_per_m3: 1040
# Gravity is off: the thesis does not say how the hand was oriented, and the quasi-static
# model has none (the objects weigh about 2 N against 25 N of grip).
gravity_m_per_s2: [0, 0, 0]
# The holding-torque test: the torque about the object's axis rises at this rate from zero
# after the grasp has settled; the object slips when its spin about its axis first exceeds
# slip_speed (a gross slide: the hand's elastic give turns it at about 0.1 rad/s).
# The disk's placement: its axis normal to the palm, centred as in the quasi-static model
# (grasp::thesisDisk), its lower face this far above the palm. `reproduce grasp` tries each
# height of the sweep (44 mm is the quasi-static model's placement) and reports the best grip,
# as the experimenter places the disk; `grasp simulate` uses disk_lower_face_above_palm_mm.
disk_lower_face_above_palm_mm: 20
disk_sweep_lower_face_above_palm_mm: [0, 10, 20, 30, 44]
torque_ramp_Nm_per_s: 1.0
torque_ramp_max_Nm: 8
slip_speed_rad_per_s: 1.0
