# Measurement and task scenarios on the world: speed runs, push recovery, task courses, the
# sprint and drive-ball tasks, single-robot set-ups. Raw measurements only.
holowalk_library(protocols DEPS holowalk::referee)
