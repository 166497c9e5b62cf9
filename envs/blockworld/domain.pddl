;;; Blocksworld with four operators (learnact).
;;; Untyped STRIPS. One arm moves single blocks between the table and
;;; the tops of other blocks.

(define (domain blocksworld-4ops)
  (:requirements :strips)

  (:predicates
    (clear ?x)       ; nothing is stacked on ?x and the arm does not hold it
    (on-table ?x)    ; ?x stands directly on the table
    (arm-empty)      ; the arm holds nothing
    (holding ?x)     ; the arm holds ?x
    (on ?x ?y))      ; ?x stands directly on ?y

  ;; Lift a clear block off the table.
  (:action pickup
    :parameters (?ob)
    :precondition (and (clear ?ob)
                       (on-table ?ob)
                       (arm-empty))
    :effect (and (holding ?ob)
                 (not (clear ?ob))
                 (not (on-table ?ob))
                 (not (arm-empty))))

  ;; Set the held block down on the table.
  (:action putdown
    :parameters (?ob)
    :precondition (holding ?ob)
    :effect (and (clear ?ob)
                 (arm-empty)
                 (on-table ?ob)
                 (not (holding ?ob))))

  ;; Place the held block ?ob on top of the clear block ?underob.
  (:action stack
    :parameters (?ob ?underob)
    :precondition (and (clear ?underob)
                       (holding ?ob))
    :effect (and (arm-empty)
                 (clear ?ob)
                 (on ?ob ?underob)
                 (not (clear ?underob))
                 (not (holding ?ob))))

  ;; Lift the clear block ?ob off the block ?underob.
  (:action unstack
    :parameters (?ob ?underob)
    :precondition (and (on ?ob ?underob)
                       (clear ?ob)
                       (arm-empty))
    :effect (and (holding ?ob)
                 (clear ?underob)
                 (not (on ?ob ?underob))
                 (not (clear ?ob))
                 (not (arm-empty)))))
