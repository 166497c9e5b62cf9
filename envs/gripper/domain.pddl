;;; Gripper (IPC-1998 STRIPS version, learnact formatting).
;;; Untyped: rooms, balls and grippers are told apart by the unary
;;; predicates room, ball and gripper. The robot Robby has two grippers
;;; and carries balls between rooms.

(define (domain gripper-strips)

  (:predicates
    (room ?r)          ; ?r is a room
    (ball ?b)          ; ?b is a ball
    (gripper ?g)       ; ?g is one of Robby's grippers
    (at-robby ?r)      ; Robby is in room ?r
    (at ?b ?r)         ; ball ?b lies in room ?r
    (free ?g)          ; gripper ?g holds nothing
    (carry ?o ?g))     ; gripper ?g holds ball ?o

  ;; Robby walks from room ?from to room ?to.
  (:action move
    :parameters (?from ?to)
    :precondition (and (room ?from)
                       (room ?to)
                       (at-robby ?from))
    :effect (and (at-robby ?to)
                 (not (at-robby ?from))))

  ;; Robby picks up ball ?obj in room ?room with the free gripper ?gripper.
  (:action pick
    :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj)
                       (room ?room)
                       (gripper ?gripper)
                       (at ?obj ?room)
                       (at-robby ?room)
                       (free ?gripper))
    :effect (and (carry ?obj ?gripper)
                 (not (at ?obj ?room))
                 (not (free ?gripper))))

  ;; Robby puts the ball ?obj held by ?gripper down in room ?room.
  (:action drop
    :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj)
                       (room ?room)
                       (gripper ?gripper)
                       (carry ?obj ?gripper)
                       (at-robby ?room))
    :effect (and (at ?obj ?room)
                 (free ?gripper)
                 (not (carry ?obj ?gripper)))))
