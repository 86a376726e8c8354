# Execution back-ends: the worker-process pool (Boost.Process, which needs Boost.Filesystem in
# 1.74), the Slurm back-end, progress and ETA; one runner interface (exec/job.h).
holowalk_library(exec DEPS holowalk::core Boost::filesystem)
