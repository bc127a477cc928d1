// Transparent huge pages for large arrays, asked for before they are filled.
// Where the kernel backs memory with huge pages only on request (its setting
// `madvise`, Debian's default), a large array is faulted in 4 KB at a time as
// it is first written (Documentation/Benchmarks.md, "Huge pages").
#ifndef paraadapt_HugePages_h
#define paraadapt_HugePages_h

#include <cstddef>
#include <vector>

namespace paraadapt
{
/// Asks for huge pages on the whole 2 MB pages inside [data, data + bytes).
/// Linux only; elsewhere, and for small ranges, nothing.
void AdviseHugePages(void* data, std::size_t bytes);

/// Gives `v` fresh room for n elements, with huge pages asked for, unless it
/// already has the room: call before the resize or assign that fills it.
/// The contents are dropped.
template <class T>
void ReserveHuge(std::vector<T>& v, std::size_t n)
{
  if (v.capacity() >= n)
    return;
  std::vector<T>().swap(v);
  v.reserve(n);
  AdviseHugePages(v.data(), n * sizeof(T));
}
} // namespace paraadapt

#endif
