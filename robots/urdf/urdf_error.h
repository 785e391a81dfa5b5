// The error of everything that reads a URDF or configures the URDF robot: the message names the
// file (and the joint, link or option) and says what to change.
#ifndef DIRTREL_ROBOTS_URDF_URDF_ERROR_H_
#define DIRTREL_ROBOTS_URDF_URDF_ERROR_H_

#include <stdexcept>

namespace dirtrel {
namespace urdf {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_URDF_ERROR_H_
