#include "core/motion.h"

#include <algorithm>
#include <stdexcept>

namespace reactgan {

Motion Motion::slice(int begin, int count) const {
  if (begin < 0 || count < 0 || begin + count > frames)
    throw std::out_of_range("Motion::slice: frames out of range");
  Motion out(count, joints, fps);
  const size_t stride = static_cast<size_t>(joints) * 3;
  std::copy(positions.begin() + begin * stride, positions.begin() + (begin + count) * stride,
            out.positions.begin());
  return out;
}

}  // namespace reactgan
