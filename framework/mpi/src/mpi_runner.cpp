#include "starling/mpi_runner.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"
#include "starling/experiment/results_directory.hpp"
#include "starling/experiment/run_matrix.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <ostream>
#include <set>
#include <thread>

namespace starling::mpi {

namespace {

using nlohmann::json;

// The messages between rank 0 and the other ranks.
enum Tag : int {
    request = 1,  // rank -> 0: give me a run (no payload)
    assign = 2,   // 0 -> rank: a run's index, or -1: no more
    result = 3,   // rank -> 0: 8 bytes of index, then the run's runs.jsonl line
    failure = 4,  // rank -> 0: 8 bytes of index, then what the run threw
    goodbye = 5,  // rank -> 0: this rank has sent everything and stops
};

std::string with_index(std::uint64_t index, const std::string& text) {
    std::string bytes(sizeof index, '\0');
    std::memcpy(bytes.data(), &index, sizeof index);
    return bytes + text;
}

std::uint64_t index_of(const std::string& bytes) {
    std::uint64_t index = 0;
    if (bytes.size() >= sizeof index) std::memcpy(&index, bytes.data(), sizeof index);
    return index;
}

void send_bytes(const std::string& bytes, int tag) {
    MPI_Send(bytes.data(), int(bytes.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
}

std::string receive_bytes(const MPI_Status& probed) {
    int count = 0;
    MPI_Get_count(&probed, MPI_BYTE, &count);
    std::string bytes(std::size_t(count), '\0');
    MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return bytes;
}

struct Peer {
    std::string host;
    long pid = 0;
    std::set<std::size_t> runs;  // in progress there
    bool gone = false;           // said goodbye
};

// Rank 0: hands runs out, writes every finished run, keeps ranks.json current.
class Coordinator {
  public:
    Coordinator(const RunMatrix& matrix, ResultsDirectory& directory, std::vector<Peer> peers,
                std::size_t threads, const RunnerOptions& options)
        : matrix_(matrix),
          directory_(directory),
          peers_(std::move(peers)),
          pending_(directory.pending().begin(), directory.pending().end()),
          threads_(threads),
          progress_(options.log, options.progress, matrix.specs().size(), directory.done_before()),
          started_(utc_now()),
          interrupt_(options.interrupt) {}

    // Returns the first failure ("" for none) once every rank has stopped.
    std::string run(std::size_t& done_now) {
        write_ranks();
        std::atomic<bool> local_done{false};
        std::thread local([&] {
            RunPool pool;
            pool.next = [&]() -> std::optional<RunSpec> {
                std::lock_guard lock(mutex_);
                auto spec = take();
                if (spec) {
                    peers_[0].runs.insert(spec->index);
                    write_ranks();
                }
                return spec;
            };
            pool.finished = [&](const RunSpec& spec, RunResult&&, std::string&& line) {
                std::lock_guard lock(mutex_);
                finished(0, spec.index, line);
            };
            pool.failed = [&](const RunSpec& spec, const std::string& what) {
                std::lock_guard lock(mutex_);
                fail(0, spec.index, what);
            };
            run_pool(matrix_, threads_, pool);
            local_done = true;
        });
        try {
            serve(local_done);
        } catch (...) {
            {
                std::lock_guard lock(mutex_);
                if (error_.empty()) error_ = "rank 0 stopped";  // hand out nothing more
            }
            local.join();
            throw;
        }
        local.join();
        progress_.finish();
        done_now = done_now_;
        return error_;
    }

  private:
    // Answers the other ranks until every one has said goodbye and the local threads are done.
    void serve(const std::atomic<bool>& local_done) {
        auto pause = std::chrono::microseconds(100);
        while (true) {
            if (interrupt_)
                if (const int signal_number = interrupt_->load()) stop_now(signal_number);
            {
                std::lock_guard lock(mutex_);
                const bool others_gone = std::all_of(peers_.begin() + 1, peers_.end(),
                                                     [](const Peer& p) { return p.gone; });
                if (others_gone && local_done) break;
            }
            int flag = 0;
            MPI_Status status;
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
            if (!flag) {
                std::this_thread::sleep_for(pause);  // no busy wait: rank 0 runs runs too
                pause = std::min(pause * 2, std::chrono::microseconds(5000));
                continue;
            }
            pause = std::chrono::microseconds(100);
            const int from = status.MPI_SOURCE;
            const std::string bytes = receive_bytes(status);
            std::lock_guard lock(mutex_);
            Peer& peer = peers_.at(std::size_t(from));
            switch (status.MPI_TAG) {
                case request: {
                    const auto spec = take();
                    std::int64_t index = spec ? std::int64_t(spec->index) : -1;
                    if (spec) {
                        peer.runs.insert(spec->index);
                        write_ranks();
                    }
                    MPI_Send(&index, 1, MPI_INT64_T, from, assign, MPI_COMM_WORLD);
                    break;
                }
                case result:
                    finished(std::size_t(from), index_of(bytes), bytes.substr(8));
                    break;
                case failure:
                    fail(std::size_t(from), index_of(bytes), bytes.substr(8));
                    break;
                case goodbye:
                    peer.gone = true;
                    break;
                default:
                    break;
            }
        }
    }

    // A stop signal (rank 0's command catches SIGINT and SIGTERM; mpirun sends SIGTERM to every
    // rank when one dies or the job is cancelled, Slurm at a job's time limit): between two
    // messages, with the directory's lock held so that no local thread is writing a line, rank 0
    // says what is kept and ends; mpirun then stops the other ranks. Their runs in progress are
    // lost and redone by --resume (ranks.json names them).
    [[noreturn]] void stop_now(int signal_number) {
        std::lock_guard lock(mutex_);
        const std::size_t done = directory_.done_before() + done_now_;
        const std::string message = fmt::format(
            "\nstarling run: rank 0 stopped by {} (a Ctrl-C, the job cancelled or at its time "
            "limit, or another rank died: see mpirun's message) after {} of {} runs ({} done "
            "now); they are kept in {}, and {} lists the runs that were in progress.\nContinue "
            "with: mpirun ... starling run {} --out {} --resume\n",
            signal_number == SIGINT ? "SIGINT" : "SIGTERM", done, matrix_.specs().size(), done_now_,
            directory_.directory().string(), (directory_.directory() / ranks_file_name).string(),
            matrix_.experiment().file.string(), directory_.directory().string());
        std::fwrite(message.data(), 1, message.size(), stderr);
        std::fflush(stderr);
        std::fflush(stdout);
        std::_Exit(128 + signal_number);
    }

    // Under mutex_: the next run to hand out, or nothing (none left, or a run failed).
    std::optional<RunSpec> take() {
        if (!error_.empty() || pending_.empty()) return std::nullopt;
        RunSpec spec = pending_.front();
        pending_.pop_front();
        return spec;
    }

    void finished(std::size_t rank, std::uint64_t index, const std::string& line) {
        Peer& peer = peers_.at(rank);
        if (!peer.runs.erase(index))
            throw Error(fmt::format("rank {} ({}) sent run {}, which it was not given", rank,
                                    peer.host, index));
        directory_.append(line);
        write_ranks();
        ++done_now_;
        progress_.run_finished();
    }

    void fail(std::size_t rank, std::uint64_t index, const std::string& what) {
        Peer& peer = peers_.at(rank);
        peer.runs.erase(index);
        if (error_.empty())
            error_ = fmt::format("{} failed on rank {} ({}, pid {}): {}",
                                 matrix_.describe(matrix_.specs().at(index)), rank, peer.host,
                                 peer.pid, what);
        write_ranks();
    }

    void write_ranks() {
        json ranks = json::array();
        for (std::size_t r = 0; r < peers_.size(); ++r)
            ranks.push_back({{"rank", r},
                             {"host", peers_[r].host},
                             {"pid", peers_[r].pid},
                             {"runs", peers_[r].runs}});
        results::write_file_atomically(
            directory_.directory() / ranks_file_name,
            json{{"started", started_}, {"ranks", ranks}}.dump(1) + "\n");
    }

    const RunMatrix& matrix_;
    ResultsDirectory& directory_;
    std::vector<Peer> peers_;
    std::deque<RunSpec> pending_;
    std::size_t threads_;
    ProgressReport progress_;
    std::string started_;
    std::mutex mutex_;  // everything above that changes, and the directory
    std::string error_;
    std::size_t done_now_ = 0;
    const std::atomic<int>* interrupt_;  // a stop signal caught, or 0 (RunnerOptions::interrupt)
};

// Any other rank: asks for runs while it has a free thread, runs them, sends them back.
std::size_t work(const RunMatrix& matrix, std::size_t threads) {
    std::mutex mutex;
    std::condition_variable work_ready, sent_ready;
    std::deque<RunSpec> queue;  // given, not started
    bool closed = false;
    struct Outgoing {
        int tag;
        std::string bytes;
    };
    std::deque<Outgoing> outbox;
    std::thread pool_thread([&] {
        RunPool pool;
        pool.next = [&]() -> std::optional<RunSpec> {
            std::unique_lock lock(mutex);
            work_ready.wait(lock, [&] { return closed || !queue.empty(); });
            if (queue.empty()) return std::nullopt;
            RunSpec spec = queue.front();
            queue.pop_front();
            return spec;
        };
        pool.finished = [&](const RunSpec& spec, RunResult&&, std::string&& line) {
            std::lock_guard lock(mutex);
            outbox.push_back({result, with_index(spec.index, line)});
            sent_ready.notify_one();
        };
        pool.failed = [&](const RunSpec& spec, const std::string& what) {
            std::lock_guard lock(mutex);
            outbox.push_back({failure, with_index(spec.index, what)});
            sent_ready.notify_one();
        };
        run_pool(matrix, threads, pool);
    });

    const auto close = [&] {
        {
            std::lock_guard lock(mutex);
            closed = true;
            work_ready.notify_all();
        }
        pool_thread.join();
    };
    std::size_t in_flight = 0, done = 0;
    bool stopped = false;
    try {
        while (true) {
            while (!stopped && in_flight < threads) {
                MPI_Send(nullptr, 0, MPI_BYTE, 0, request, MPI_COMM_WORLD);
                std::int64_t index = -1;
                MPI_Recv(&index, 1, MPI_INT64_T, 0, assign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                if (index < 0) {
                    stopped = true;
                    break;
                }
                std::lock_guard lock(mutex);
                queue.push_back(matrix.specs().at(std::size_t(index)));
                ++in_flight;
                work_ready.notify_one();
            }
            if (in_flight == 0) break;
            std::deque<Outgoing> sending;
            {
                std::unique_lock lock(mutex);
                sent_ready.wait(lock, [&] { return !outbox.empty(); });
                sending.swap(outbox);
            }
            for (const Outgoing& out : sending) {
                send_bytes(out.bytes, out.tag);
                --in_flight;
                if (out.tag == result) ++done;
                if (out.tag == failure) {
                    // No more runs here; those given but not started are simply not done (rank 0
                    // stops handing out runs, and --resume does them).
                    stopped = true;
                    std::lock_guard lock(mutex);
                    in_flight -= queue.size();
                    queue.clear();
                }
            }
        }
    } catch (...) {
        close();
        throw;
    }
    close();
    MPI_Send(nullptr, 0, MPI_BYTE, 0, goodbye, MPI_COMM_WORLD);
    return done;
}

}  // namespace

RunnerOutcome run_experiment(const Experiment& experiment, const Registry& registry,
                             const RunnerOptions& options, const Session& session) {
    const auto session_start = std::chrono::steady_clock::now();
    if (options.shard) throw Error("--shard cannot be used under mpirun: MPI hands the runs out");
    if (!options.output_directory) throw Error("an MPI run needs a results directory (--out)");
    const bool root = session.rank() == 0;

    // Every rank builds every component; any rank's failure stops all of them.
    std::unique_ptr<RunMatrix> matrix;
    std::string error;
    try {
        matrix = std::make_unique<RunMatrix>(experiment, registry);
    } catch (const std::exception& e) {
        error = e.what();
    }
    if (const auto agreed = session.agree(error); !agreed.empty()) throw Error(agreed);

    // Every rank read the same experiment (on a cluster, each node reads its own copy).
    const json comparable = results::comparable_experiment(to_json(experiment));
    const std::string rank0 = session.broadcast(comparable.dump());
    if (comparable.dump() != rank0) {
        error = fmt::format(
            "it read another experiment from {} than rank 0 (they differ at {}); every rank "
            "must see the same file",
            experiment.file.string(), first_difference(json::parse(rank0), comparable));
    }
    if (const auto agreed = session.agree(error); !agreed.empty()) throw Error(agreed);

    // Rank 0 opens the directory: locks it, checks it, finds what is done.
    std::unique_ptr<ResultsDirectory> directory;
    if (root) try {
            directory = std::make_unique<ResultsDirectory>(*matrix, *options.output_directory,
                                                           options.resume, std::nullopt);
        } catch (const std::exception& e) {
            error = e.what();
        }
    if (const auto agreed = session.agree(error); !agreed.empty()) throw Error(agreed);

    // Who is who, for ranks.json and for the reports.
    const std::string me = fmt::format("{}\n{}", session.host(), long(::getpid()));
    std::vector<Peer> peers;
    std::vector<char> names(std::size_t(session.size()) * 256, '\0');
    std::vector<char> mine(256, '\0');
    std::memcpy(mine.data(), me.data(), std::min<std::size_t>(me.size(), 255));
    MPI_Gather(mine.data(), 256, MPI_CHAR, names.data(), 256, MPI_CHAR, 0, MPI_COMM_WORLD);
    for (int r = 0; root && r < session.size(); ++r) {
        const std::string entry(names.data() + std::size_t(r) * 256);
        const auto newline = entry.find('\n');
        peers.push_back({entry.substr(0, newline),
                         std::strtol(entry.c_str() + newline + 1, nullptr, 10),
                         {},
                         r == 0});
    }

    RunnerOutcome outcome;
    outcome.runs_total = matrix->specs().size();
    const std::size_t threads = runner_threads(options.threads, matrix->specs().size());
    if (root) {
        outcome.runs_done_before = directory->done_before();
        outcome.dropped_torn_line = directory->dropped_torn_line();
        outcome.left_in_progress = directory->interrupted();
        if (options.log && !outcome.left_in_progress.empty())
            *options.log << "starling run: " << outcome.left_in_progress << "\n";
        const std::size_t manifest_threads =
            runner_threads(options.threads, directory->pending().size());
        try {
            directory->start(manifest_threads);
            Coordinator coordinator(*matrix, *directory, std::move(peers), threads, options);
            error = coordinator.run(outcome.runs_done_now);
            if (error.empty()) directory->finish(manifest_threads);
        } catch (const std::exception& e) {
            // Rank 0 cannot go on (a disk that is full, a rank that broke the protocol), and the
            // others wait for it: stop the whole job. The finished runs are on disk.
            if (options.log)
                *options.log << "starling run: rank 0 (" << session.host() << "): " << e.what()
                             << "; stopping the job (continue later with --resume)\n";
            session.abort(1);
        }
    } else {
        try {
            outcome.runs_done_now = work(*matrix, threads);
        } catch (const std::exception& e) {
            if (options.log)
                *options.log << "starling run: rank " << session.rank() << " (" << session.host()
                             << "): " << e.what() << "; stopping the job\n";
            session.abort(1);
        }
    }
    if (const auto agreed = session.broadcast(error); !agreed.empty()) throw Error(agreed);
    outcome.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
    return outcome;
}

}  // namespace starling::mpi
