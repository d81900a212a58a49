"""Evaluation: running agents over episodes, metrics tables, rollouts with videos and plots."""
