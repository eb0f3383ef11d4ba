# agents/training: pretraining and evaluation in simulation — the ADP agent
# (or a baseline) playing MdpEnv against the scripted opponents — and the
# fidelity check of the simulated table (action games, ball height, Table 7.3).
file(GLOB KICKER_TRAINING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_training EXPORT training
  SOURCES ${KICKER_TRAINING_SOURCES}
  PUBLIC_DEPS kicker_adp kicker_baselines kicker_games kicker_gym kicker_opponents)

# agents/training/mpi: the training rounds and evaluations across MPI ranks,
# built when an MPI is installed (Open MPI: libopenmpi-dev); without it
# `kicker` runs as one process, as it always can
option(KICKER_MPI "Build the MPI parts when an MPI is found" ON)
if(KICKER_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(KICKER_MPI AND MPI_CXX_FOUND)
  file(GLOB KICKER_TRAINING_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cc)
  # (linked into the command line, not part of the installed package)
  add_library(kicker_training_mpi STATIC ${KICKER_TRAINING_MPI_SOURCES})
  target_include_directories(kicker_training_mpi PUBLIC ${KICKER_INCLUDE_ROOT})
  target_compile_options(kicker_training_mpi PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(kicker_training_mpi PUBLIC kicker_training MPI::MPI_CXX)
  # the C API only (Open MPI's deprecated C++ bindings stay out)
  target_compile_definitions(kicker_training_mpi PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX KICKER_HAVE_MPI)
endif()
