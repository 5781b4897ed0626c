#pragma once
// One process's part in an MPI job: MPI initialised on construction (threads funnelled: only the
// thread that made the Session calls MPI) and finalised on destruction, and the few collective
// steps the MPI runner and the `starling run` command need. Every function marked collective
// must be called by every rank, in the same order.

#include <string>

namespace starling::mpi {

// The MPI library this starling was built with ("Open MPI v4.1.4, ..."), first line only.
std::string library_version();

class Session {
  public:
    Session();
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    const std::string& host() const { return host_; }

    // Collective. Every rank gives its error ("" for none); every rank gets the same answer: ""
    // when no rank had one, else one message: a rank's error alone when it is the only one
    // (prefixed "rank R (host): " when it is not rank 0's), the distinct errors with their ranks
    // otherwise.
    std::string agree(const std::string& error) const;
    // Collective: rank 0's text, on every rank.
    std::string broadcast(const std::string& text) const;
    // Ends every rank of the job at once (for what cannot be agreed on: rank 0 failing while
    // the other ranks wait for work).
    [[noreturn]] void abort(int code) const;

  private:
    int rank_ = 0;
    int size_ = 1;
    std::string host_;
};

}  // namespace starling::mpi
