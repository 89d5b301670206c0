/* Ping-pong between two MPI ranks: one-way time of a message of n doubles, and the time of
   an MPI_Allreduce of one double. Built and run by bench/mpi_transport.py. */
#include <mpi.h>
#include <stdio.h>

int main(int argc, char **argv)
{
  static double buf[4000];
  const int sizes[] = {500, 1000, 2500, 4000}, reps = 20000;
  int me;
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  for (int q = 0; q < 4; q++) {
    const int n = sizes[q];
    MPI_Barrier(MPI_COMM_WORLD);
    double t0 = MPI_Wtime();
    for (int k = 0; k < reps; k++) {
      if (me == 0) {
        MPI_Send(buf, n, MPI_DOUBLE, 1, 0, MPI_COMM_WORLD);
        MPI_Recv(buf, n, MPI_DOUBLE, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      } else if (me == 1) {
        MPI_Recv(buf, n, MPI_DOUBLE, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Send(buf, n, MPI_DOUBLE, 0, 0, MPI_COMM_WORLD);
      }
    }
    const double one_way = (MPI_Wtime() - t0) / reps / 2.0;
    double x = me, y;
    t0 = MPI_Wtime();
    for (int k = 0; k < reps; k++) MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const double reduce = (MPI_Wtime() - t0) / reps;
    if (me == 0) printf("%d,%.3f,%.3f\n", n, one_way * 1e6, reduce * 1e6);
  }
  MPI_Finalize();
  return 0;
}
