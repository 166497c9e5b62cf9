;;; Barman (IPC-2011 STRIPS version with the AgentBoard parameter lists,
;;; learnact formatting).
;;; A two-handed robot barman fills shot glasses with ingredients from
;;; dispensers, mixes cocktails in a shaker and serves them in shots.
;;; Shaker fill levels are the objects l0, l1, ... chained by `next`.

(define (domain barman)
  (:requirements :strips :typing)

  (:types
    hand level beverage dispenser container - object
    ingredient cocktail - beverage
    shot shaker - container)

  (:predicates
    (ontable ?c - container)                    ; ?c stands on the table
    (holding ?h - hand ?c - container)          ; hand ?h holds ?c
    (handempty ?h - hand)                       ; hand ?h holds nothing
    (empty ?c - container)                      ; ?c holds no drink
    (contains ?c - container ?b - beverage)     ; ?c holds beverage ?b
    (clean ?c - container)                      ; ?c is clean
    (used ?c - container ?b - beverage)         ; ?c is dirty from ?b
    (dispenses ?d - dispenser ?i - ingredient)  ; ?d gives ingredient ?i
    (shaker-empty-level ?s - shaker ?l - level) ; level of ?s when empty
    (shaker-level ?s - shaker ?l - level)       ; current level of ?s
    (next ?l1 - level ?l2 - level)              ; ?l2 is one above ?l1
    (unshaked ?s - shaker)                      ; ?s has unmixed content
    (shaked ?s - shaker)                        ; ?s holds a mixed cocktail
    (cocktail-part1 ?c - cocktail ?i - ingredient)
    (cocktail-part2 ?c - cocktail ?i - ingredient))

  ;; Take a container from the table with an empty hand.
  (:action grasp
    :parameters (?h - hand ?c - container)
    :precondition (and (ontable ?c) (handempty ?h))
    :effect (and (holding ?h ?c)
                 (not (ontable ?c))
                 (not (handempty ?h))))

  ;; Put a held container back on the table.
  (:action leave
    :parameters (?h - hand ?c - container)
    :precondition (holding ?h ?c)
    :effect (and (handempty ?h)
                 (ontable ?c)
                 (not (holding ?h ?c))))

  ;; Fill a clean, empty shot held in ?h1 from a dispenser (?h2 free).
  (:action fill-shot
    :parameters (?s - shot ?i - ingredient ?h1 ?h2 - hand ?d - dispenser)
    :precondition (and (holding ?h1 ?s)
                       (handempty ?h2)
                       (dispenses ?d ?i)
                       (empty ?s)
                       (clean ?s))
    :effect (and (contains ?s ?i)
                 (used ?s ?i)
                 (not (empty ?s))
                 (not (clean ?s))))

  ;; Fill again an empty shot that was last used for the same ingredient.
  (:action refill-shot
    :parameters (?s - shot ?i - ingredient ?h1 ?h2 - hand ?d - dispenser)
    :precondition (and (holding ?h1 ?s)
                       (handempty ?h2)
                       (dispenses ?d ?i)
                       (empty ?s)
                       (used ?s ?i))
    :effect (and (contains ?s ?i)
                 (not (empty ?s))))

  ;; Pour away the drink of a held shot.
  (:action empty-shot
    :parameters (?h - hand ?p - shot ?b - beverage)
    :precondition (and (holding ?h ?p)
                       (contains ?p ?b))
    :effect (and (empty ?p)
                 (not (contains ?p ?b))))

  ;; Wash an empty, used shot held in ?h1 (?h2 must be free).
  (:action clean-shot
    :parameters (?s - shot ?b - beverage ?h1 ?h2 - hand)
    :precondition (and (holding ?h1 ?s)
                       (handempty ?h2)
                       (empty ?s)
                       (used ?s ?b))
    :effect (and (clean ?s)
                 (not (used ?s ?b))))

  ;; Pour an ingredient from a held shot into a clean, empty shaker.
  (:action pour-shot-to-clean-shaker
    :parameters (?s - shot ?i - ingredient ?d - shaker ?h1 - hand ?l ?l1 - level)
    :precondition (and (holding ?h1 ?s)
                       (contains ?s ?i)
                       (empty ?d)
                       (clean ?d)
                       (shaker-level ?d ?l)
                       (next ?l ?l1))
    :effect (and (empty ?s)
                 (contains ?d ?i)
                 (unshaked ?d)
                 (shaker-level ?d ?l1)
                 (not (contains ?s ?i))
                 (not (empty ?d))
                 (not (clean ?d))
                 (not (shaker-level ?d ?l))))

  ;; Pour an ingredient from a held shot into a shaker that already holds
  ;; unmixed ingredients.
  (:action pour-shot-to-used-shaker
    :parameters (?s - shot ?i - ingredient ?d - shaker ?h1 - hand ?l ?l1 - level)
    :precondition (and (holding ?h1 ?s)
                       (contains ?s ?i)
                       (unshaked ?d)
                       (shaker-level ?d ?l)
                       (next ?l ?l1))
    :effect (and (empty ?s)
                 (contains ?d ?i)
                 (shaker-level ?d ?l1)
                 (not (contains ?s ?i))
                 (not (shaker-level ?d ?l))))

  ;; Pour away the cocktail of a held, shaken shaker.
  (:action empty-shaker
    :parameters (?h - hand ?s - shaker ?b - cocktail ?l ?l1 - level)
    :precondition (and (holding ?h ?s)
                       (contains ?s ?b)
                       (shaked ?s)
                       (shaker-level ?s ?l)
                       (shaker-empty-level ?s ?l1))
    :effect (and (empty ?s)
                 (shaker-level ?s ?l1)
                 (not (shaked ?s))
                 (not (shaker-level ?s ?l))
                 (not (contains ?s ?b))))

  ;; Wash an empty shaker held in ?h1 (?h2 must be free).
  (:action clean-shaker
    :parameters (?h1 ?h2 - hand ?s - shaker)
    :precondition (and (holding ?h1 ?s)
                       (handempty ?h2)
                       (empty ?s))
    :effect (clean ?s))

  ;; Mix the two ingredients of cocktail ?b in a held shaker.
  (:action shake
    :parameters (?b - cocktail ?d1 ?d2 - ingredient ?s - shaker ?h1 ?h2 - hand)
    :precondition (and (holding ?h1 ?s)
                       (handempty ?h2)
                       (contains ?s ?d1)
                       (contains ?s ?d2)
                       (cocktail-part1 ?b ?d1)
                       (cocktail-part2 ?b ?d2)
                       (unshaked ?s))
    :effect (and (shaked ?s)
                 (contains ?s ?b)
                 (not (unshaked ?s))
                 (not (contains ?s ?d1))
                 (not (contains ?s ?d2))))

  ;; Serve one portion of the shaker's drink into a clean, empty shot; the
  ;; shaker level drops from ?l to ?l1.
  (:action pour-shaker-to-shot
    :parameters (?b - beverage ?d - shot ?h - hand ?s - shaker ?l ?l1 - level)
    :precondition (and (holding ?h ?s)
                       (shaked ?s)
                       (empty ?d)
                       (clean ?d)
                       (contains ?s ?b)
                       (shaker-level ?s ?l)
                       (next ?l1 ?l))
    :effect (and (contains ?d ?b)
                 (shaker-level ?s ?l1)
                 (not (clean ?d))
                 (not (empty ?d))
                 (not (shaker-level ?s ?l)))))
