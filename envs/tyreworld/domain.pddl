;;; Tyreworld (typed STRIPS version as used by AgentBoard, learnact
;;; formatting).
;;; Replace flat wheels: open the boot, fetch the tools and the spare
;;; wheels, loosen the nuts, jack up each hub, swap the wheels, inflate
;;; the spares, fasten and tighten the nuts again and stow everything.
;;; The tools wrench, pump and jack are domain constants.

(define (domain tyreworld)
  (:requirements :strips :typing)

  (:types
    obj - object
    tool wheel nut - obj
    container hub - object)

  (:constants wrench pump jack - tool)

  (:predicates
    (isopen ?x - container)          ; the container is open
    (closed ?x - container)          ; the container is closed
    (have ?x - obj)                  ; the agent holds ?x
    (in ?x - obj ?y - container)     ; ?x is stored in container ?y
    (loose ?x - nut ?y - hub)        ; nut ?x sits loosely on hub ?y
    (tight ?x - nut ?y - hub)        ; nut ?x is tightened on hub ?y
    (unlocked ?x - container)        ; the container is unlocked
    (on-ground ?x - hub)             ; hub ?x rests on the ground
    (not-on-ground ?x - hub)         ; hub ?x is jacked up
    (inflated ?x - wheel)            ; wheel ?x is inflated
    (not-inflated ?x - wheel)        ; wheel ?x is flat
    (fastened ?x - hub)              ; the nuts of hub ?x are done up
    (unfastened ?x - hub)            ; hub ?x has no nuts on it
    (free ?x - hub)                  ; no wheel is mounted on hub ?x
    (on ?x - wheel ?y - hub)         ; wheel ?x is mounted on hub ?y
    (intact ?x - wheel))             ; wheel ?x is not punctured

  (:action open
    :parameters (?x - container)
    :precondition (and (unlocked ?x) (closed ?x))
    :effect (and (isopen ?x)
                 (not (closed ?x))))

  (:action close
    :parameters (?x - container)
    :precondition (isopen ?x)
    :effect (and (closed ?x)
                 (not (isopen ?x))))

  ;; Take ?x out of the open container ?y.
  (:action fetch
    :parameters (?x - obj ?y - container)
    :precondition (and (in ?x ?y) (isopen ?y))
    :effect (and (have ?x)
                 (not (in ?x ?y))))

  ;; Store the held ?x in the open container ?y.
  (:action put-away
    :parameters (?x - obj ?y - container)
    :precondition (and (have ?x) (isopen ?y))
    :effect (and (in ?x ?y)
                 (not (have ?x))))

  ;; Loosen a tight nut with the wrench while the hub is on the ground.
  (:action loosen
    :parameters (?x - nut ?y - hub)
    :precondition (and (have wrench) (tight ?x ?y) (on-ground ?y))
    :effect (and (loose ?x ?y)
                 (not (tight ?x ?y))))

  ;; Tighten a loose nut with the wrench while the hub is on the ground.
  (:action tighten
    :parameters (?x - nut ?y - hub)
    :precondition (and (have wrench) (loose ?x ?y) (on-ground ?y))
    :effect (and (tight ?x ?y)
                 (not (loose ?x ?y))))

  ;; Raise a hub with the jack; the jack stays under the hub.
  (:action jack-up
    :parameters (?y - hub)
    :precondition (and (on-ground ?y) (have jack))
    :effect (and (not-on-ground ?y)
                 (not (on-ground ?y))
                 (not (have jack))))

  ;; Lower a raised hub and take the jack back.
  (:action jack-down
    :parameters (?y - hub)
    :precondition (not-on-ground ?y)
    :effect (and (on-ground ?y)
                 (have jack)
                 (not (not-on-ground ?y))))

  ;; Remove a loose nut from a raised hub with the wrench.
  (:action undo
    :parameters (?x - nut ?y - hub)
    :precondition (and (not-on-ground ?y) (fastened ?y) (have wrench) (loose ?x ?y))
    :effect (and (have ?x)
                 (unfastened ?y)
                 (not (fastened ?y))
                 (not (loose ?x ?y))))

  ;; Put a held nut back (loosely) on a raised, unfastened hub.
  (:action do-up
    :parameters (?x - nut ?y - hub)
    :precondition (and (have wrench) (unfastened ?y) (not-on-ground ?y) (have ?x))
    :effect (and (loose ?x ?y)
                 (fastened ?y)
                 (not (unfastened ?y))
                 (not (have ?x))))

  ;; Take a wheel off a raised hub whose nuts are removed.
  (:action remove-wheel
    :parameters (?x - wheel ?y - hub)
    :precondition (and (not-on-ground ?y) (on ?x ?y) (unfastened ?y))
    :effect (and (have ?x)
                 (free ?y)
                 (not (on ?x ?y))))

  ;; Mount a held wheel on a raised, free, unfastened hub.
  (:action put-on-wheel
    :parameters (?x - wheel ?y - hub)
    :precondition (and (have ?x) (free ?y) (unfastened ?y) (not-on-ground ?y))
    :effect (and (on ?x ?y)
                 (not (free ?y))
                 (not (have ?x))))

  ;; Inflate an intact, flat wheel with the pump.
  (:action inflate
    :parameters (?x - wheel)
    :precondition (and (have pump) (not-inflated ?x) (intact ?x))
    :effect (and (inflated ?x)
                 (not (not-inflated ?x)))))
