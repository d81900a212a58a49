"""The user's jobs, one module each: ``main(argv) -> int`` behind ``mjmultion <sub-name>`` (`mjmultion.cli`)
and its front end ``tools/<name>.py``. The parser of each has ``prog="mjmultion <sub-name>"``, the module
docstring as its description and `mjmultion.cli.HelpFormatter` (defaults shown)."""
