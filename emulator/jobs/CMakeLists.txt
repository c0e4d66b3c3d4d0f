# The list job (`m44 list`): the installation's first demonstration.
m44_library(m44_jobs SOURCES list_job.cpp DEPENDS m44_machine)
