"""Retrospective learning after a task: policy, procedural subgoals, pre/postconditions."""
