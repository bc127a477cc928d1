// Step times of a filter on stderr when PARAADAPT_TIMING is set: a profiling
// aid for the filters' own steps (conversion, adjacency, exchanges), which
// the kernel benchmarks do not see.
#ifndef vtkParaAdaptStepTimer_h
#define vtkParaAdaptStepTimer_h

#include <chrono>
#include <cstdlib>
#include <iostream>

class vtkParaAdaptStepTimer
{
public:
  explicit vtkParaAdaptStepTimer(const char* filter)
    : Filter(filter)
    , On(std::getenv("PARAADAPT_TIMING") != nullptr)
    , Last(std::chrono::steady_clock::now())
  {
  }
  /// Prints the time since the last mark (or the construction).
  void Mark(const char* step)
  {
    if (!this->On)
    {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    std::cerr << this->Filter << ": " << step << " "
              << std::chrono::duration<double>(now - this->Last).count() << " s\n";
    this->Last = now;
  }

private:
  const char* Filter;
  bool On;
  std::chrono::steady_clock::time_point Last;
};

#endif
