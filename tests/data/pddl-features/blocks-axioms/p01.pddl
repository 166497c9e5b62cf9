; Written for learnact's tests: blocks-axioms has no problem files of its own. Like the IPC
; blocks problems it states (clear ...) and (handempty) in the initial state, which the rules
; derive anyway.
(define (problem BLOCKS-3-0)
(:domain BLOCKS)
(:objects A B C)
(:INIT (CLEAR C) (ON C A) (ONTABLE A) (ONTABLE B) (CLEAR B) (HANDEMPTY))
(:goal (AND (ON A B) (ON B C)))
)
