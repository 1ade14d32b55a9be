"""Contract of `bioaware grasp simulate` (the SoftHand's ch. 2.3 trials in MuJoCo): the JSON, the
forces' consistency, and bad input. Short trials (a partial closure in a few simulated seconds):
the full ones are `reproduce grasp`'s."""
from clitest import CliTestCase


class GraspSimulateCli(CliTestCase):
    def test_partial_closure_on_the_cylinder(self):
        obj = self.json_ok("grasp", "simulate", "--object", "cylinder", "--closure", "70", "--duration", "3", "--no-torque", "--json")
        for key in ("hand", "object", "closure_percent", "settled_closure_percent", "tension_N", "stall_tension_N", "motor_stalled",
                    "palm_force_N", "total_normal_force_N", "contacts", "object_drift_m", "torque_tested", "holding_torque_Nm",
                    "slipped", "joint_names", "q_joints", "links", "object_pose", "mujoco_warnings", "friction_coefficient", "thesis"):
            self.assertIn(key, obj)
        self.assertEqual(obj["object"]["name"], "cylinder_45mm")
        self.assertEqual(obj["closure_percent"], 70)
        self.assertFalse(obj["torque_tested"])
        self.assertIsNone(obj["holding_torque_Nm"])
        self.assertEqual(len(obj["q_joints"]), 19)
        self.assertLessEqual(obj["tension_N"], obj["stall_tension_N"] + 1e-9)
        # The palm's share and the total are sums of the listed contacts' normal forces.
        total = sum(c["normal_force_N"] for c in obj["contacts"])
        palm = sum(c["normal_force_N"] for c in obj["contacts"] if c["finger"] == "palm")
        self.assertAlmostEqual(total, obj["total_normal_force_N"], places=9)
        self.assertAlmostEqual(palm, obj["palm_force_N"], places=9)
        self.assertGreater(palm, 0)  # the fingers press the cylinder into the palm
        for c in obj["contacts"]:
            self.assertGreaterEqual(c["normal_force_N"], 0)
            n = c["normal"]
            self.assertAlmostEqual(sum(x * x for x in n), 1.0, places=9)
            # The force on the object has its normal component along the normal into the object.
            self.assertAlmostEqual(sum(f * x for f, x in zip(c["force_N"], n)), c["normal_force_N"], places=6)
        self.assertIn("palm", obj["links"])

    def test_disk_torque_ramp(self):
        obj = self.json_ok("grasp", "simulate", "--object", "disk", "--closure", "60", "--duration", "3", "--disk-height-mm", "20", "--json")
        self.assertEqual(obj["object"]["name"], "disk_95mm")
        self.assertAlmostEqual(obj["object"]["center_m"][2], 0.009 + 0.020 + 0.010, places=12)
        self.assertTrue(obj["torque_tested"])
        self.assertGreaterEqual(obj["holding_torque_Nm"], 0)
        if obj["slipped"]:
            self.assertGreater(abs(obj["rotation_at_slip_rad"]), 0)

    def test_bad_input_names_the_option(self):
        self.bad_input("grasp", "simulate", "--object", "cube", "--json", mentions=("--object", "cube"))
        self.bad_input("grasp", "simulate", "--object", "disk", "--closure", "120", "--json", mentions=("--closure", "120"))
        self.bad_input("grasp", "simulate", "--object", "cylinder", "--duration", "0", "--json", mentions=("--duration",))
        self.bad_input("grasp", "simulate", "--object", "cylinder", "--disk-height-mm", "10", "--json", mentions=("--disk-height-mm",))
        self.bad_input("grasp", "simulate", "--object", "disk", "--disk-height-mm", "-3", "--json", mentions=("--disk-height-mm",))
        self.bad_input("grasp", "simulate", "--object", "disk", "--hand", "the_first_hand", "--json", mentions=("softhand",))
        self.bad_input("grasp", "simulate", "--object", "disk", "--hand", "no_such_hand", "--json", mentions=("--hand", "no_such_hand"))
        self.bad_input("grasp", "simulate", "--object", "disk", "--physics", "no_such.yaml", "--json", mentions=("--physics",))
