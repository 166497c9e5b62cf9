;;; Towers of Hanoi, written for learnact's tests: a domain the project does not ship.
;;; Pegs and discs are both places a disc can sit on; (smaller ?x ?y) says ?y may sit on ?x
;;; (every peg is "smaller" than every disc in this sense). No action changes smaller.
(define (domain hanoi)
  (:requirements :strips)
  (:predicates (clear ?x) (on ?x ?y) (smaller ?x ?y))
  (:action move
    :parameters (?disc ?from ?to)
    :precondition (and (smaller ?to ?disc) (on ?disc ?from) (clear ?disc) (clear ?to))
    :effect (and (clear ?from) (on ?disc ?to) (not (on ?disc ?from)) (not (clear ?to)))))
