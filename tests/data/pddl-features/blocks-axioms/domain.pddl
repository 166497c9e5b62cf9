;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;
;;; 4 Op-blocks world
;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;

(define (domain BLOCKS)
  (:requirements :strips :adl :derived-predicates)
  (:predicates (on ?x ?y)
               (noton ?x ?y)
	       (ontable ?x)
	       (clear ?x)
	       (handempty)
	       (holding ?x)
	       (notholding ?x)
	       )

 (:derived (notholding ?a) (not (holding ?a)))
 (:derived (handempty) (forall (?b) (notholding ?b)))
 (:derived (noton ?a ?b) (not (on ?a ?b)))
 ;;(:derived (clear ?a) (and (not (holding ?a)) (forall (?b) (not (on ?b ?a)))))
 (:derived (clear ?a) (and (not (holding ?a)) (forall (?b) (noton ?b ?a))))
  
  (:action pick-up
	     :parameters (?x)
	     :precondition (and (clear ?x) (ontable ?x) (handempty))
	     :effect
	     (and (not (ontable ?x))
		   (holding ?x)))

  (:action put-down
	     :parameters (?x)
	     :precondition (holding ?x)
	     :effect
	     (and (not (holding ?x))
		   (ontable ?x)))
  (:action stack
	     :parameters (?x ?y)
	     :precondition (and (holding ?x) (clear ?y))
	     :effect
	     (and (not (holding ?x))
		   (on ?x ?y)))
  (:action unstack
	     :parameters (?x ?y)
	     :precondition (and (on ?x ?y) (clear ?x) (handempty))
	     :effect
	     (and (holding ?x)
		   (not (on ?x ?y)))))
