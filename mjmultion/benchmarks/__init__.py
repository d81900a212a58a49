"""The timing code that `mjmultion bench` (mjmultion/commands/bench.py) runs: render, robot, mapping,
planning, learning, distributed.

A top layer beside `mjmultion.commands`: these modules import the stages they time (down to the
renderer, up to agents and evaluation), and no stage imports them, so the library's layers keep
pointing one way.
"""
