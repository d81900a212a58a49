"""The MultiON task: episodes, environment, rewards, metrics."""
