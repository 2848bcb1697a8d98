#include "siz_f_worst_case.hpp"

#include <cmath>

namespace cpt::bench {

void fill_worst_case(Queue& queue, std::size_t n) {
  queue.clear();
  for (std::size_t i = 0; i < n; ++i) {
    (void)queue.push({100.0 * static_cast<double>(i), 0.0}, i, 3.14159);
  }
}

siz::SizParams worst_case_params() {
  siz::SizParams p;
  p.eps_f_m = 5.0;
  p.n_ini = 1;
  p.n_min = 1;
  return p;
}

void fill_typical(Queue& queue, std::size_t n) {
  queue.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    const bool tail = i % 3 == 0;
    const double x = tail ? 20.0 + 2.5 * k : 10.0 + 1.5 * std::sin(k);
    const double y = tail ? 4.0 * std::cos(k) : 1.5 * std::cos(1.7 * k);
    (void)queue.push({x, y}, i, 3.14159);
  }
}

siz::SizParams typical_params() {
  siz::SizParams p;
  p.eps_f_m = 5.0;
  p.n_ini = 5;
  p.n_min = 3;
  return p;
}

}  // namespace cpt::bench
