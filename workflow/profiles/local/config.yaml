# Snakemake profile for this machine (docs/workflow.md). Snakemake 7.21 reads options from a file only
# through a profile (--profile DIR or $SNAKEMAKE_PROFILE), and refuses to run without a core count; this
# profile supplies it, so that `snakemake figures` works as typed once SNAKEMAKE_PROFILE names this
# directory (environment set-up in docs/workflow.md, "Cores"; `make figures` passes it itself).
cores: all
# A job killed mid-way (Ctrl-C, a lost node) leaves its outputs marked incomplete: rerun those jobs rather
# than stop (granpack and the workflow's scripts write atomically, so nothing half-written is trusted).
rerun-incomplete: true
show-failed-logs: true
# The greedy job selector, not the ILP one (snakemake's default when python3-pulp is installed, as Debian's
# snakemake has it): the ILP runs a CBC solve in the main process before every batch of jobs, with the cores
# idle meanwhile; this workflow has no temporary files for it to optimise (measured: docs/performance.md,
# "Workflow"; make bench, section workflow).
scheduler: greedy
