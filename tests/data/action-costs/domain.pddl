; A road network whose roads have lengths: the plan's cost is the distance driven.
(define (domain roads)
  (:requirements :typing :action-costs)
  (:types town)
  (:predicates (at ?t - town) (road ?from ?to - town))
  (:functions (total-cost) - number (road-length ?from ?to - town) - number)
  (:action drive
    :parameters (?from ?to - town)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (not (at ?from)) (at ?to) (increase (total-cost) (road-length ?from ?to)))))
