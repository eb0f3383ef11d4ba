// main() of the MPI tests: every rank runs every test (the tests split the
// work between rank 0 and the others); only rank 0 prints. Run under
// `mpirun -n K` (CTest runs each for K = 1, 2 and 3).
#include <mpi.h>

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define KICKER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KICKER_ASAN 1
#endif
#endif
#ifdef KICKER_ASAN
// Under AddressSanitizer (scripts/test --sanitize): Open MPI's libraries
// and components have no frame pointers, so the fast unwinder stops at
// their first frame and what Open MPI keeps at exit could not be matched to
// them (scripts/lsan.supp); the slow unwinder names them. Options given in
// ASAN_OPTIONS still override these.
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
extern "C" const char* __lsan_default_options() { return "fast_unwind_on_malloc=0"; }
#endif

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
