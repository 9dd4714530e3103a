// MPI for `csmp sweep` under mpirun (or srun): the ranks split the cases (shard_range), each
// runs its slice on its threads, and rank 0 receives the others' outcomes and writes the one
// result, in case order, the same bytes as a run in one process.
//
// csmp does not link MPI. When an MPI launcher started it (OMPI_COMM_WORLD_SIZE, PMI_SIZE or
// PMIX_RANK in the environment), it loads libcsmp_mpi.so (mpi_module.c, built against the
// system's MPI): CSMP_MPI_MODULE, else beside the csmp executable, else ../lib/csmp/ from it.
#pragma once

#include <memory>
#include <string>

namespace csmp::sweep {

class Mpi {
  public:
    // Under an MPI launcher: the initialised world. Not under one: nullptr and `why` empty.
    // Under one but the module cannot be loaded or MPI cannot start: nullptr and `why`.
    static std::unique_ptr<Mpi> attach(std::string& why);
    ~Mpi();
    Mpi(const Mpi&) = delete;
    Mpi& operator=(const Mpi&) = delete;

    [[nodiscard]] int rank() const { return rank_; }
    [[nodiscard]] int size() const { return size_; }
    bool send_to_root(const std::string& bytes);
    bool receive(int from, std::string& bytes);
    int max(int value); // the largest of every rank's value
    [[noreturn]] void abort(int code);

  private:
    Mpi() = default;
    struct Api;
    std::unique_ptr<Api> api_;
    void* handle_ = nullptr;
    int rank_ = 0, size_ = 1;
};

} // namespace csmp::sweep
