// main() of the MPI tests: every rank runs every test (the tests split the
// work between rank 0 and the others); only rank 0 prints. Run under
// `mpirun -n K` (CTest runs each for K = 1, 2 and 3).
#include <mpi.h>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) delete ::testing::UnitTest::GetInstance()->listeners().Release(::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  const int failed = RUN_ALL_TESTS();
  MPI_Finalize();
  return failed;
}
