; Sort Clutter mobile manipulation domain (RH-TAMP paper, sections 5.1.2 and 6.1.3):
; a base that drives between stations (the tables), an arm that picks and places near
; the station the base stands at, and a tray on the base that carries up to its
; capacity of objects between stations.
;
; Message fact       ->  PDDL
;   on(a, b)               (on a b)          movable a stands on station or slot b
;   inHand(a)              (in-hand a)       the gripper holds a
;   obstructs(o, x)        (obstructs o x)   o blocks reaching object, station or slot x
;                                             from every base pose the reasoner tried
;   obstructsHere(o, x)    (obstructs-here o x)  the same, seen from where the base stands
;   outOfReach(a)          (out-of-reach a)  no grasp of a reaches from where the base
;                                             stands (a drive or re-dock forgets it)
;   near(t)                (near t)          the base stands where the arm works on t
;   loaded(a)              (loaded a)        a rides in the tray
;   within(s, t)           (within s t)      slot s lies on station t
;   station(t)             t is typed `station` (static; the other surfaces are slots)
;   tray(r)                r is typed `tray`: the base's tray, for load and unload
; Objects of a PlanRequest are typed `movable`. A station (a table) holds many objects
; (pick/place), a slot one (stack/unstack), as in the Non-Monotonic domain.
; Bookkeeping that problem.py derives from the request: (hand-empty) iff no inHand
; fact, and (taken-at a t) for the object a in hand and the station t the base is
; near; (lost) iff no near fact (the base stands at no station, as at the start);
; (free s) for each slot s with nothing on it; the tray's fill as (tray-count nK) over
; the counts n0..nC (C the request's tray capacity) chained by (succ nK nK+1); the
; functions (travel a b) and (approach b) from the request's travel times ((travel t t)
; is a re-dock at t). `redock(t)` and `approach(t)` become navigate(t). Plans name
; load and unload by their object and the tray.
;
; Costs are estimated robot time in tenths of a second: a drive costs its travel time,
; every arm action 30 (the ~3 s of a pick or place). So the planner trades drives for
; arm moves at their real price and uses the tray to drive less.
;
; A tray fill counter rather than tray places: the objects in the tray are
; interchangeable, and numbered places multiplied the states the search visits.
(define (domain sort-clutter)
  (:requirements :typing :negative-preconditions :existential-preconditions
                 :conditional-effects :action-costs)
  (:types movable support count - thing
          station slot tray - support)
  (:predicates
    (on ?a - movable ?b - support)
    (in-hand ?a - movable)
    (taken-at ?a - movable ?t - station)
    (hand-empty)
    (free ?s - slot)
    (obstructs ?o - movable ?x - thing)
    (obstructs-here ?o - movable ?x - thing)
    (out-of-reach ?a - movable)
    (near ?t - station)
    (lost)
    (within ?s - slot ?t - station)
    (loaded ?a - movable)
    (tray-count ?n - count)
    (succ ?n ?m - count))
  (:functions
    (total-cost) - number
    (travel ?from ?to - station) - number
    (approach ?to - station) - number)

  ; The base stands at a new pose after any drive: what was seen blocking or out of
  ; reach from the old pose alone (obstructs-here, out-of-reach) is unknown again; what
  ; blocked from every pose tried (obstructs) stays.
  (:action navigate
    :parameters (?from ?to - station)
    :precondition (and (near ?from) (hand-empty) (not (near ?to)))
    :effect (and (not (near ?from)) (near ?to)
                 (forall (?o - movable ?x - thing) (not (obstructs-here ?o ?x)))
                 (forall (?o - movable) (not (out-of-reach ?o)))
                 (increase (total-cost) (travel ?from ?to))))

  ; The first drive, from wherever the base stands (at no station).
  (:action approach
    :parameters (?to - station)
    :precondition (and (lost) (hand-empty))
    :effect (and (not (lost)) (near ?to)
                 (increase (total-cost) (approach ?to))))

  ; A new base pose at the station the base stands at (see navigate).
  (:action redock
    :parameters (?t - station)
    :precondition (and (near ?t) (hand-empty))
    :effect (and (forall (?o - movable ?x - thing) (not (obstructs-here ?o ?x)))
                 (forall (?o - movable) (not (out-of-reach ?o)))
                 (increase (total-cost) (travel ?t ?t))))

  (:action pick
    :parameters (?a - movable ?t - station)
    :precondition (and (on ?a ?t)
                       (hand-empty)
                       (near ?t)
                       (not (exists (?o - movable) (obstructs ?o ?a)))
                       (not (exists (?o - movable) (obstructs-here ?o ?a)))
                       (not (out-of-reach ?a)))
    :effect (and (in-hand ?a)
                 (taken-at ?a ?t)
                 (not (hand-empty))
                 (not (on ?a ?t))
                 ; once lifted away, a blocks nothing it used to block
                 (forall (?x - thing) (not (obstructs ?a ?x)))
                 (forall (?x - thing) (not (obstructs-here ?a ?x)))
                 (increase (total-cost) 30)))

  (:action place
    :parameters (?a - movable ?t - station)
    :precondition (and (in-hand ?a)
                       (taken-at ?a ?t)
                       (near ?t)
                       (not (exists (?o - movable) (obstructs ?o ?t)))
                       (not (exists (?o - movable) (obstructs-here ?o ?t))))
    :effect (and (not (in-hand ?a))
                 (not (taken-at ?a ?t))
                 (hand-empty)
                 (on ?a ?t)
                 (increase (total-cost) 30)))

  (:action unstack
    :parameters (?a - movable ?s - slot ?t - station)
    :precondition (and (on ?a ?s)
                       (hand-empty)
                       (near ?t)
                       (within ?s ?t)
                       (not (exists (?o - movable) (obstructs ?o ?a)))
                       (not (exists (?o - movable) (obstructs-here ?o ?a)))
                       (not (out-of-reach ?a)))
    :effect (and (in-hand ?a)
                 (taken-at ?a ?t)
                 (not (hand-empty))
                 (not (on ?a ?s))
                 (free ?s)
                 (forall (?x - thing) (not (obstructs ?a ?x)))
                 (forall (?x - thing) (not (obstructs-here ?a ?x)))
                 (increase (total-cost) 30)))

  (:action stack
    :parameters (?a - movable ?s - slot ?t - station)
    :precondition (and (in-hand ?a)
                       (taken-at ?a ?t)
                       (free ?s)
                       (near ?t)
                       (within ?s ?t)
                       (not (exists (?o - movable) (obstructs ?o ?s)))
                       (not (exists (?o - movable) (obstructs-here ?o ?s))))
    :effect (and (not (in-hand ?a))
                 (not (taken-at ?a ?t))
                 (hand-empty)
                 (on ?a ?s)
                 (not (free ?s))
                 (increase (total-cost) 30)))

  (:action load
    :parameters (?a - movable ?r - tray ?n ?m - count)
    :precondition (and (in-hand ?a) (tray-count ?n) (succ ?n ?m))
    :effect (and (not (in-hand ?a))
                 (forall (?t - station) (not (taken-at ?a ?t)))
                 (hand-empty)
                 (loaded ?a)
                 (not (tray-count ?n))
                 (tray-count ?m)
                 (increase (total-cost) 30)))

  (:action unload
    :parameters (?a - movable ?r - tray ?t - station ?m ?n - count)
    :precondition (and (loaded ?a) (hand-empty) (near ?t) (tray-count ?m) (succ ?n ?m))
    :effect (and (in-hand ?a)
                 (taken-at ?a ?t)
                 (not (hand-empty))
                 (not (loaded ?a))
                 (not (tray-count ?m))
                 (tray-count ?n)
                 (increase (total-cost) 30))))
