#include "starling/mpi_session.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <thread>
#include <vector>

namespace starling::mpi {

std::string library_version() {
    char text[MPI_MAX_LIBRARY_VERSION_STRING] = {};
    int length = 0;
    MPI_Get_library_version(text, &length);  // allowed before MPI_Init
    std::string version(text, std::size_t(length));
    const auto end = version.find_first_of(",\r\n");  // "Open MPI v4.1.4, package: ..."
    if (end != std::string::npos) version.resize(end);
    while (!version.empty() && (version.back() == ',' || version.back() == ' '))
        version.pop_back();
    return version;
}

Session::Session() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw Error("MPI_Init_thread failed");
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw Error(
            "the MPI library does not allow threads beside the one that calls it "
            "(MPI_THREAD_FUNNELED), which starling's ranks need");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(name, &length);
    host_.assign(name, std::size_t(length));
}

Session::~Session() {
    MPI_Finalize();
}

namespace {

// Waits for a request without the busy polling of a blocking MPI call: a rank that waits for
// the others (for the last runs of a job, say) leaves its core to the ranks still running.
void wait_quietly(MPI_Request& request) {
    auto pause = std::chrono::microseconds(50);
    for (int done = 0;;) {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::microseconds(5000));
    }
}

}  // namespace

std::string Session::broadcast(const std::string& text) const {
    unsigned long long length = text.size();
    MPI_Request request;
    MPI_Ibcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD, &request);
    wait_quietly(request);
    std::string received = rank_ == 0 ? text : std::string(std::size_t(length), '\0');
    if (length > 0) {
        MPI_Ibcast(received.data(), int(length), MPI_CHAR, 0, MPI_COMM_WORLD, &request);
        wait_quietly(request);
    }
    return received;
}

std::string Session::agree(const std::string& error) const {
    // Each rank's error and host, gathered at rank 0.
    const std::string mine = error.empty() ? std::string() : host_ + '\n' + error;
    int length = int(mine.size());
    std::vector<int> lengths(std::size_t(size_), 0);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(std::size_t(size_), 0);
    int total = 0;
    for (int r = 0; r < size_; ++r) {
        offsets[std::size_t(r)] = total;
        total += lengths[std::size_t(r)];
    }
    std::string all(std::size_t(rank_ == 0 ? total : 0), '\0');
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                0, MPI_COMM_WORLD);
    std::string answer;
    if (rank_ == 0) {
        std::map<std::string, std::vector<std::string>> ranks_by_error;  // error -> "rank R (host)"
        std::vector<std::string> order;
        for (int r = 0; r < size_; ++r) {
            if (lengths[std::size_t(r)] == 0) continue;
            const std::string entry = all.substr(std::size_t(offsets[std::size_t(r)]),
                                                 std::size_t(lengths[std::size_t(r)]));
            const auto newline = entry.find('\n');
            const std::string text = entry.substr(newline + 1);
            if (!ranks_by_error.count(text)) order.push_back(text);
            ranks_by_error[text].push_back(
                fmt::format("rank {} ({})", r, entry.substr(0, newline)));
        }
        if (order.size() == 1) {
            const auto& ranks = ranks_by_error[order.front()];
            const bool everywhere = int(ranks.size()) == size_;
            const bool rank0_only = ranks.size() == 1 && lengths[0] > 0;
            answer =
                everywhere || rank0_only ? order.front() : ranks.front() + ": " + order.front();
        } else {
            for (const auto& text : order) {
                if (!answer.empty()) answer += "; ";
                answer += fmt::format("{}: {}", fmt::join(ranks_by_error[text], ", "), text);
            }
        }
    }
    return broadcast(answer);
}

void Session::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort();  // MPI_Abort does not return
}

}  // namespace starling::mpi
