// The one place that calls MPI, built as its own module (MpiModule.h).
#include "cli/MpiModule.h"

#include <mpi.h>

#include <algorithm>

namespace {

class OpenMpiWorld final : public Cli::MpiWorld {
public:
    OpenMpiWorld() {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
        MPI_Comm local = MPI_COMM_NULL;
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
        if (local != MPI_COMM_NULL) {
            MPI_Comm_size(local, &localSize_);
            MPI_Comm_free(&local);
        }
    }

    int rank() const override { return rank_; }
    int size() const override { return size_; }
    int localSize() const override { return localSize_; }

    // The lengths with one MPI_Gather, then every rank's bytes to rank 0 in
    // pieces of at most 1 GiB, rank after rank, so that no MPI count (an int)
    // limits a report's size.
    std::vector<std::string> gatherAtRoot(const std::string& text) override {
        constexpr std::size_t piece = std::size_t{1} << 30;
        constexpr int tag = 1;
        unsigned long long length = text.size();
        std::vector<unsigned long long> lengths(rank_ == 0 ? static_cast<std::size_t>(size_) : 0);
        MPI_Gather(&length, 1, MPI_UNSIGNED_LONG_LONG, lengths.data(), 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
        if (rank_ != 0) {
            for (std::size_t at = 0; at < text.size(); at += piece)
                MPI_Send(text.data() + at, static_cast<int>(std::min(piece, text.size() - at)), MPI_CHAR, 0, tag,
                         MPI_COMM_WORLD);
            return {};
        }
        std::vector<std::string> texts(static_cast<std::size_t>(size_));
        texts[0] = text;
        for (int r = 1; r < size_; ++r) {
            std::string& t = texts[static_cast<std::size_t>(r)];
            t.resize(static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)]));
            for (std::size_t at = 0; at < t.size(); at += piece)
                MPI_Recv(&t[at], static_cast<int>(std::min(piece, t.size() - at)), MPI_CHAR, r, tag, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE);
        }
        return texts;
    }

    int shareFromRoot(int value) override {
        MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
        return value;
    }

private:
    int rank_ = 0, size_ = 1, localSize_ = 1;
};

}  // namespace

extern "C" Cli::MpiWorld* fgcMpiModuleStart_v1(int* argc, char*** argv) {
    // Worker threads train the worlds; only the main thread calls MPI.
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    return new OpenMpiWorld();
}

extern "C" void fgcMpiModuleFinish_v1(Cli::MpiWorld* world) {
    delete world;
    MPI_Finalize();
}
