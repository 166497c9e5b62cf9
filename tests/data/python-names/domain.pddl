; Names a Python function cannot have as they are: parameters that are keywords (?in, ?from,
; ?class, ?lambda) or have a hyphen (?loc-from, ?loc-to), two actions and two predicates whose
; names differ only by '-' and '_', and an action named like a builtin.
(define (domain python-names)
  (:requirements :strips :typing)
  (:types room item)
  (:predicates (at ?i - item ?r - room)
               (door ?from ?to - room)
               (held-by ?i - item ?r - room)
               (held_by ?i - item))
  (:action move
    :parameters (?in - item ?from ?loc-to - room)
    :precondition (and (at ?in ?from) (door ?from ?loc-to))
    :effect (and (not (at ?in ?from)) (at ?in ?loc-to)))
  (:action pick-up
    :parameters (?class - item ?loc-from - room)
    :precondition (and (at ?class ?loc-from))
    :effect (and (held-by ?class ?loc-from)))
  (:action pick_up
    :parameters (?class - item ?lambda - room)
    :precondition (and (held-by ?class ?lambda))
    :effect (and (held_by ?class)))
  (:action set
    :parameters (?i - item ?r - room)
    :precondition (and (held_by ?i) (at ?i ?r))
    :effect (and (not (at ?i ?r)))))
