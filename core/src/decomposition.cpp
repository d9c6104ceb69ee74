#include "tptd/decomposition.h"

namespace tptd {

std::string_view to_string(VertexKind k) {
  switch (k) {
    case VertexKind::corner:
      return "corner";
    case VertexKind::face_saddle:
      return "face_saddle";
    case VertexKind::body_saddle:
      return "body_saddle";
  }
  return "corner";
}

std::string_view to_string(Scheme s) {
  switch (s) {
    case Scheme::five_fold:
      return "5fold";
    case Scheme::six_fold:
      return "6fold";
    case Scheme::tptd:
      return "tptd";
    case Scheme::std_single:
      return "std";
    case Scheme::ctd:
      return "ctd";
  }
  return "tptd";
}

bool parse_scheme(std::string_view text, Scheme& out) {
  for (Scheme s :
       {Scheme::five_fold, Scheme::six_fold, Scheme::tptd, Scheme::std_single, Scheme::ctd}) {
    if (text == to_string(s)) {
      out = s;
      return true;
    }
  }
  return false;
}

}  // namespace tptd
