"""Facts about the robots, in one place for every world that models them.

The same URDF feeds Pinocchio/coal (reasoner, motion planner) and PyBullet
(simulator), so the planned and the simulated robot are the same robot. For an arm the
wheel ships without a hand (the UR5), the gripper is described here and
`services.common.robot_models` writes the combined arm + gripper URDF from it and says
which file each world loads (`urdf_path`, `srdf_path`).
"""

from __future__ import annotations

import importlib.util
import sysconfig
from dataclasses import dataclass
from pathlib import Path


def robots_share_dir() -> Path:
    """The `share` folder of the example-robot-data wheel (the package dir for URDFs)."""
    share = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share"
    if not (share / "example-robot-data").is_dir():
        raise FileNotFoundError(f"example-robot-data not found under {share}")
    return share


Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class ParallelGripper:
    """A two-finger parallel gripper of boxes (and a disc coupling) on an arm's flange.

    Frames: z is the flange normal (the approach), y the fingers' travel, x across the
    fingers. Each finger is a prismatic joint whose value is the distance from the
    centre plane to its pad's inner face, 0 (closed) to `stroke`. The tool frame sits
    between the pads' centres, `coupling_length + pad_centre` out of the flange.
    """

    mount_link: str  # the arm link it is fixed to; its z must be the flange normal
    link_prefix: str
    stroke: float  # m per finger
    coupling_length: float  # m, flange to the gripper's own base face
    coupling_radius: float
    housing_size: Vec3  # x, y, z; from the base face down to where the fingers hang
    pad_size: Vec3  # x (width), y (thickness), z (length along the approach)
    pad_centre: float  # m from the base face to the pads' centre
    finger_thickness: float  # m, the finger body behind each pad (along y)
    finger_width: float  # m, along x
    # Kilograms: most of a hand's mass is in its housing (motor, screw); a finger link
    # carries only its pad's slide (see ROBOTIQ_2F85_LIKE).
    coupling_mass: float
    housing_mass: float
    finger_mass: float
    max_force: float  # N per finger
    max_speed: float  # m/s per finger

    def __post_init__(self) -> None:
        if self.stroke <= 0:
            raise ValueError("stroke: must be > 0")
        if self.pad_centre - self.pad_size[2] / 2.0 < self.housing_size[2]:
            raise ValueError("pad_centre: the pads must hang below the housing")

    @property
    def tcp_offset(self) -> float:
        """How far the tool frame is from the mount link's origin along its z (m)."""
        return self.coupling_length + self.pad_centre


def pybullet_data_dir() -> Path:
    """The folder of the pybullet_data wheel (the Husky's URDF and meshes). Found by
    its import spec: the service images keep only its `husky` folder, which leaves a
    namespace package without the wheel's `getDataPath`."""
    spec = importlib.util.find_spec("pybullet_data")
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError("pybullet_data is not installed")
    return Path(next(iter(spec.submodule_search_locations)))


@dataclass(frozen=True)
class MobileBase:
    """A wheeled base carrying an arm and a tray, driven as a rigid body in the plane.

    Frames: the base frame is the file's root link on the floor, x forward, z up; the
    scene's `robot.base` is its pose in the world. Every link of the file is renamed
    `<link_prefix>_<name>` so it cannot clash with the arm's own names.
    """

    urdf: str  # relative to pybullet_data_dir()
    link_prefix: str
    mount_link: str  # the file's link the arm and the tray are fixed to
    arm_mount: Vec3  # the arm root's origin in the base frame (the arm's yaw is the base's)
    tray_centre: Vec3  # the tray plate's top face centre in the base frame
    tray_size: Vec3  # x, y, thickness
    tray_capacity: int  # cylinders it carries at once
    footprint: tuple[float, float]  # length, width (m): the floor outline, bumpers and wheels
    max_speed: float  # m/s forward or back
    max_yaw_rate: float  # rad/s
    max_acceleration: float  # m/s^2
    max_yaw_acceleration: float  # rad/s^2
    chassis_mass: float  # kg, the whole base as one body in the simulator


@dataclass(frozen=True)
class RobotFacts:
    name: str
    urdf: str  # relative to robots_share_dir(); for a robot with `gripper`, the bare arm
    srdf: str
    arm_joints: tuple[str, ...]
    finger_joints: tuple[str, ...]
    tool_frame: str
    home: tuple[float, ...]
    # Finger joint value (per finger, m) while approaching a grasp, and its limits.
    finger_open: float
    finger_closed: float
    # Rated joint acceleration limits, rad/s^2 (velocity limits come from the URDF).
    max_acceleration: tuple[float, ...]
    # A gripper modelled by this project, for an arm URDF that has none.
    gripper: ParallelGripper | None = None
    # The wheeled base the arm stands on, for a mobile manipulator.
    mobile: MobileBase | None = None


PANDA = RobotFacts(
    name="panda",
    urdf="example-robot-data/robots/panda_description/urdf/panda.urdf",
    srdf="example-robot-data/robots/panda_description/srdf/panda.srdf",
    arm_joints=tuple(f"panda_joint{i}" for i in range(1, 8)),
    finger_joints=("panda_finger_joint1", "panda_finger_joint2"),
    # panda_hand_tcp sits between the finger pads, 0.1034 m past the hand flange.
    tool_frame="panda_hand_tcp",
    home=(0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398),
    # 0.03 m per finger: a 0.06 m opening around a 0.03 m cylinder.
    finger_open=0.03,
    finger_closed=0.0,
    # Franka's datasheet limits for joints 1..7.
    max_acceleration=(15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0),
)

# Modelled on the Robotiq 2F-85's published figures: 85 mm stroke (0.0425 m per
# finger), 20-235 N grip force, 20-150 mm/s, 0.925 kg; silicone pads 22 x 37.5 mm,
# 6.35 mm thick (the sizes in Robotiq's own URDF description); a UR coupling of ~11 mm;
# a body ~75 mm across, its finger pivots ~0.06 m from its base face.
# Simplification: the real fingers ride a four-bar linkage that keeps the pads parallel
# but swings them along the approach, from 0.130 m off the base face fully open to
# 0.144 m closed; here they slide on prismatic joints at a constant 0.143 m, where the
# real pads are when closed on a 30 mm cylinder (and within 5 mm of it over openings up
# to the 0.03 m per finger used to approach).
ROBOTIQ_2F85_LIKE = ParallelGripper(
    mount_link="tool0",
    link_prefix="gripper",
    stroke=0.0425,
    coupling_length=0.011,
    coupling_radius=0.0375,
    housing_size=(0.05, 0.075, 0.062),
    pad_size=(0.022, 0.00635, 0.0375),
    pad_centre=0.143,
    finger_thickness=0.008,
    finger_width=0.022,
    coupling_mass=0.075,
    housing_mass=0.895,  # with the fingers, the 2F-85's 0.925 kg
    # 15 g like the Panda's finger links. PyBullet ignores <mimic>, so the two fingers
    # are independent slides squeezing against each other, balanced only as well as
    # the solver converges: with 50 g fingers (nearer the real linkage's mass) a
    # cylinder crept 5 mm sideways through the hand over its lift and 2 s of holding,
    # and kept going; at 15 g it stayed within 0.2 mm.
    finger_mass=0.015,
    max_force=235.0,
    max_speed=0.15,
)

UR5 = RobotFacts(
    name="ur5",
    # The joint-limited variant (+-pi instead of +-2 pi on every joint): the same reach,
    # and IK restarts and RRT samples stay within one turn of each joint, not two.
    urdf="example-robot-data/robots/ur_description/urdf/ur5_joint_limited_robot.urdf",
    srdf="example-robot-data/robots/ur_description/srdf/ur5_joint_limited_robot.srdf",
    arm_joints=(
        "shoulder_pan_joint",
        "shoulder_lift_joint",
        "elbow_joint",
        "wrist_1_joint",
        "wrist_2_joint",
        "wrist_3_joint",
    ),
    finger_joints=("gripper_left_finger_joint", "gripper_right_finger_joint"),
    # Between the pads' centres, 0.154 m out of the flange along tool0's z (ee_link's x).
    tool_frame="gripper_tcp",
    # Upper arm up, forearm level towards +x (the table), the hand pointing down with
    # its x along +x and the fingers closing along y: the tool frame 0.28 m up at
    # (0.49, 0.11) (the UR's shoulder and wrist offsets put the arm's plane at y 0.11).
    # Of the wrist_3 angles tried (0, +-pi/2) this one gives IK from home the most
    # side grasps (docs/decisions/0008-robots-and-tool-frames.md).
    home=(0.0, -1.570796, 1.570796, -1.570796, -1.570796, -1.570796),
    finger_open=0.03,
    finger_closed=0.0,
    # UR rates no joint acceleration (its joints are torque limited; PolyScope accepts
    # up to 40 rad/s^2 for a joint move). These keep PyBullet's arm within the URDF's
    # 150 / 28 N m efforts: measured over 25 random collision-free moves timed at these
    # limits, peaks of 86 / 129 / 52 / 13 / 14 / 1 N m (the shoulder lift mostly holds
    # the arm against gravity) and tracking within 5e-5 rad; at 10 rad/s^2 on the
    # shoulder lift it saturates.
    max_acceleration=(8.0, 5.0, 8.0, 15.0, 15.0, 15.0),
    gripper=ROBOTIQ_2F85_LIKE,
)

# Clearpath's Husky from pybullet_data. Every body part collides as the box of its own
# mesh (the chassis box in the file stands 3.4 cm above the chassis mesh, so a tray on
# the plate would sit inside it), wheels as the file's cylinders; the user rail's top,
# 0.391 m off the floor, is where the arm and the tray stand
# (docs/decisions/0035-husky-ur5.md).
HUSKY = MobileBase(
    urdf="husky/husky.urdf",
    link_prefix="husky",
    mount_link="base_link",
    # Forward of the plate's centre, so the arm reaches over the front bumper to a
    # table and back over the plate to the tray.
    arm_mount=(0.25, 0.0, 0.391),
    tray_centre=(-0.25, 0.0, 0.401),
    tray_size=(0.3, 0.3, 0.01),
    tray_capacity=4,  # the paper's (section 6.1.3)
    footprint=(0.986, 0.686),
    # The RH-TAMP authors' navigation limits (their move_base settings).
    max_speed=0.5,
    max_yaw_rate=1.0,
    # What free-standing cylinders in the tray survive: a 0.03 x 0.2 m cylinder tips at
    # g r / h = 1.47 m/s^2 in theory, but in the simulator 5 of 24 tipped over on six
    # drives at 0.8 m/s^2 and 1.5 rad/s^2, none at 0.5 / 1.0 or at these, half the
    # rates they tipped at (docs/decisions/0035-husky-ur5.md).
    max_acceleration=0.4,
    max_yaw_acceleration=0.8,
    chassis_mass=50.0,  # the Husky's datasheet mass
)

HUSKY_UR5 = RobotFacts(
    name="husky_ur5",
    urdf=UR5.urdf,
    srdf=UR5.srdf,
    arm_joints=UR5.arm_joints,
    finger_joints=UR5.finger_joints,
    tool_frame=UR5.tool_frame,
    # Stowed for driving: the upper arm up and back, the hand pointing down 0.18 m
    # above the plate, inside the footprint and off the tray, so navigation plans the
    # footprint alone; the same elbow-up, wrist-down branch as the UR5's home.
    home=(0.0, -2.5, 2.3, -1.3708, -1.570796, -1.570796),
    finger_open=UR5.finger_open,
    finger_closed=UR5.finger_closed,
    max_acceleration=UR5.max_acceleration,
    gripper=ROBOTIQ_2F85_LIKE,
    mobile=HUSKY,
)

ROBOTS: dict[str, RobotFacts] = {"panda": PANDA, "ur5": UR5, "husky_ur5": HUSKY_UR5}


def robot_facts(name: str) -> RobotFacts:
    try:
        return ROBOTS[name]
    except KeyError:
        raise ValueError(f"robot: {name!r} is not supported (have: {sorted(ROBOTS)})") from None
