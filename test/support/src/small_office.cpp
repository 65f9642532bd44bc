#include "fp/test/small_office.h"

#include "fp/test/source_dir.h"

namespace fp::test {

std::string SmallOfficeDir() {
  return SourceDir() + "/datasets/small_office/";
}

FloorplanRequest SmallOfficeRequest(const std::string& mode, const std::string& base) {
  FloorplanRequest r;
  r.floorplan = SmallOfficeDir() + "small_office.png";
  r.rooms_image = SmallOfficeDir() + "small_office_gt_segmentation.png";
  r.mode = mode;
  r.output = base + ".rawlog";
  r.truth = base + ".truth";
  return r;
}

}  // namespace fp::test
