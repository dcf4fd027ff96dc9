"""The physical constants of a simulated world, and why they have these values."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Contact:
    """Friction of one body. PyBullet multiplies the lateral coefficients of the two
    bodies in contact, and mixes rolling/spinning as a*mu_b + b*mu_a."""

    lateral: float
    spinning: float
    rolling: float
    # A friction anchor keeps a sticking contact at its first point instead of letting
    # the solver's drift creep it along the surface.
    anchor: bool = False


@dataclass(frozen=True)
class PhysicsParams:
    # PyBullet's default step: its contact and motor tuning assume it.
    dt: float = 1.0 / 240.0
    gravity: float = 9.81
    solver_iterations: int = 50
    # Once the hand has closed, the solver gets more iterations: at 50 a cylinder held
    # high crept round the closing axis with nothing touching it, the solver's creep,
    # not the grip's; the closing itself stays at 50 (docs/decisions/0011-grip-physics.md).
    holding_solver_iterations: int = 400

    # Plastic cylinders on a wooden table: combined mu 0.8 * 0.8 = 0.64, so a resting
    # object stays put when the arm brushes a neighbour but slides when pushed hard.
    # A little spinning friction stops a pushed cylinder from spinning on its base
    # forever. No rolling friction between objects and surfaces: an upright cylinder
    # stands on its flat face without it, and it costs a third of the step time with
    # 15 objects resting (measured 14x vs 21x real time); a toppled cylinder is slowed
    # by the default velocity damping instead.
    object: Contact = Contact(lateral=0.8, spinning=0.002, rolling=0.0)
    surface: Contact = Contact(lateral=0.8, spinning=0.002, rolling=0.0)
    # Rubber finger pads: combined mu 1.2 * 0.8 = 0.96 against an object. Two pads
    # resist the object pivoting about the closing axis only through their spinning
    # (torsional) friction, which stands in for the contact patch of a soft pad that a
    # rigid box pad lacks; and these cylinders (0.03 m wide, 0.2 m tall) tip over past
    # 0.15 rad; 1.0 is the least of those tried at which every set-down stood upright.
    # The anchor keeps sticking contacts from creeping (docs/decisions/0011-grip-physics.md).
    finger: Contact = Contact(lateral=1.2, spinning=1.0, rolling=0.001, anchor=True)
    # A cylinder lying on its side rolls on a line contact, and a real one soon stops
    # (rolling resistance); with none, one knocked over rolled 4 m, off the table. So
    # an object lying (axis more than `lying_tilt` rad from vertical, checked every
    # `roll_check_s`) gets this rolling friction: 0.002 m stops a 0.015 m cylinder
    # pushed at 0.3 m/s within ~3 cm. Upright objects go without it (its cost is
    # ~40 % of the step time with 40 objects resting).
    lying_rolling: float = 0.002
    lying_tilt: float = 1.0
    roll_check_s: float = 0.1

    # Arm motors: PyBullet's POSITION_CONTROL is a velocity constraint
    #   v* = kp * (q_d - q) / dt + v_d (velocity gain 1)
    # capped by the joint's force limit. With the planned velocity fed forward, kp 0.3
    # removes 30 % of the remaining error every step (time constant ~12 ms): measured,
    # the arm stays within 1e-4 rad of a trapezoidal trajectory at the rated velocity
    # and acceleration limits. Forces are the URDF efforts (87 / 12 N m); the peaks
    # measured on that trajectory were 44 N m (joint 4) and 6.5 N m (wrist), so the
    # limits bind only when the arm pushes against something.
    arm_position_gain: float = 0.3
    arm_velocity_gain: float = 1.0

    # Gripper: the Franka Hand closes at up to 0.05 m/s per finger; its grasp force is
    # settable (up to 70 N continuous). 10 N per finger holds a 0.05 kg cylinder with
    # a ~35x friction margin, and it is about all the solver delivers against a stiff
    # contact at 50 iterations: measured, limits of 20 or 35 N still gave ~9 N (150
    # iterations deliver 20 N, at several times the step cost).
    finger_speed: float = 0.05
    grip_force: float = 10.0
    finger_position_gain: float = 0.3
    # Closing stops once both fingers are still (blocked by an object or closed) for
    # this long, and in any case after the bound (a full 0.04 m stroke takes 0.8 s).
    gripper_still_s: float = 0.05
    gripper_still_speed: float = 5e-3
    gripper_max_s: float = 1.0
    # Letting go, the arm waits only until each pad is this far (m) off the object;
    # the hand opens the rest of its stroke during the retreat.
    release_gap: float = 0.005

    # Objects fall from their scenario pose (a millimetre above the table) and come to
    # rest; and after each action the world runs on briefly with the arm holding still,
    # so what is observed is a resting state.
    settle_s: float = 0.5
    hold_s: float = 0.1

    # Where the floor is, below the lowest surface's underside (a table's height).
    floor_below_surfaces: float = 0.7

    # A finger touches an object when their closest distance (a geometric query, valid
    # right after a teleport too) is within this (m): the slack covers a squeezed
    # contact that the solver has just pushed apart.
    touch_distance: float = 1e-3


DEFAULT_PHYSICS = PhysicsParams()
