; Non-Monotonic manipulation domain (RH-TAMP paper, section 5.1.1: pick, place,
; stack, unstack). Slots hold one object each (stack/unstack); plain surfaces such
; as the table hold many (pick/place) and take the temporary placements.
;
; Message fact      ->  PDDL
;   on(a, b)              (on a b)            movable a stands on surface or slot b
;   inHand(a)             (in-hand a)         the gripper holds a
;   obstructs(o, x)       (obstructs o x)     o blocks reaching object, surface or slot x
;   leaveClear(s, o)      (leave-clear s o)   keep slot s empty until o has been lifted
;   cannotStack(o, s)     (cannot-stack o s)  the reasoner found no way to set o on s
;   slot(s)               s is typed `slot`   (static; every other surface is `surface`)
; Objects of a PlanRequest are typed `movable`.
; Bookkeeping that problem.py derives from the facts: (hand-empty) iff no inHand fact;
; (free s) for each slot s with nothing on it.
;
; Departures from the paper's listing, and why:
; - pick and unstack require (on a b), so the action names the real source support
;   and deletes the real (on a b);
; - stack requires (in-hand a) (the paper's text says "holding no other objects",
;   which contradicts its effect of releasing a);
; - stack targets slots only: no scene here stacks a cylinder on another one, and
;   offering it would let the planner use other cylinders as temporary stands;
; - pick also deletes (leave-clear s a): a lifted from a plain surface has been
;   reached just as much as one unstacked from a slot;
; - cannotStack is ours: a set-down with nothing movable to blame (the slot is out of
;   reach with every grasp the check tried) taught the planner nothing, and it chose
;   the same slot for a temporary placement again after every reset;
; - "nothing in hand" and "nothing on slot b" are the atoms (hand-empty) and (free b)
;   rather than negated quantifiers: Fast Downward turns those into axioms over
;   multi-valued variables whose exact negation in the FF heuristic grows
;   exponentially (a 6-object, 12-slot problem exhausted 4 GB before searching).
(define (domain non-monotonic)
  (:requirements :typing :negative-preconditions :existential-preconditions
                 :conditional-effects)
  (:types movable support - thing
          surface slot - support)
  (:predicates
    (on ?a - movable ?b - support)
    (in-hand ?a - movable)
    (hand-empty)
    (free ?s - slot)
    (obstructs ?o - movable ?x - thing)
    (leave-clear ?s - slot ?o - movable)
    (cannot-stack ?o - movable ?s - slot))

  (:action pick
    :parameters (?a - movable ?b - surface)
    :precondition (and (on ?a ?b)
                       (hand-empty)
                       (not (exists (?o - movable) (obstructs ?o ?a))))
    :effect (and (in-hand ?a)
                 (not (hand-empty))
                 (not (on ?a ?b))
                 (forall (?x - thing) (not (obstructs ?a ?x)))
                 (forall (?s - slot) (not (leave-clear ?s ?a)))))

  (:action place
    :parameters (?a - movable ?b - surface)
    :precondition (and (in-hand ?a)
                       (not (exists (?o - movable) (obstructs ?o ?b))))
    :effect (and (not (in-hand ?a))
                 (hand-empty)
                 (on ?a ?b)))

  (:action unstack
    :parameters (?a - movable ?b - slot)
    :precondition (and (on ?a ?b)
                       (hand-empty)
                       (not (exists (?o - movable) (obstructs ?o ?a))))
    :effect (and (in-hand ?a)
                 (not (hand-empty))
                 (not (on ?a ?b))
                 (free ?b)
                 (forall (?x - thing) (not (obstructs ?a ?x)))
                 (forall (?s - slot) (not (leave-clear ?s ?a)))))

  (:action stack
    :parameters (?a - movable ?b - slot)
    :precondition (and (in-hand ?a)
                       (free ?b)
                       (not (cannot-stack ?a ?b))
                       (not (exists (?o - movable) (leave-clear ?b ?o)))
                       (not (exists (?o - movable) (obstructs ?o ?b))))
    :effect (and (not (in-hand ?a))
                 (hand-empty)
                 (not (free ?b))
                 (on ?a ?b))))
