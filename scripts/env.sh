# Sourced by the scripts: the environment kerf's commands run in.
# Open MPI refuses to start as root unless told; CI containers run as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
# Plots use Debian's python3 (where python3-matplotlib and python3-h5py live), not
# whatever python3 comes first on PATH.
export KERF_PYTHON=${KERF_PYTHON:-/usr/bin/python3}
# One thread per rank in the BLAS behind PETSc: a threaded one (OpenBLAS, which a peer's
# install can make the system's libblas.so.3) starts a worker per further core in every
# rank, which would compete with the other ranks for the same cores.
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
