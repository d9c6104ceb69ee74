#include "tptd/tptd_case.h"

namespace tptd {

TptdCase classify_tptd(int s_f, int s_b) {
  if (s_b == 0 && s_f == 0) return TptdCase::i;
  if (s_b == 0 && s_f >= 1 && s_f <= 4) return TptdCase::ii;
  if (s_b == 1 && s_f >= 0 && s_f <= 4) return TptdCase::iii;
  if (s_b == 0 && s_f == 6) return TptdCase::iv;
  if ((s_b == 1 || s_b == 2) && s_f == 6) return TptdCase::v;
  return TptdCase::impossible;
}

std::string_view to_string(TptdCase c) {
  switch (c) {
    case TptdCase::i:
      return "i";
    case TptdCase::ii:
      return "ii";
    case TptdCase::iii:
      return "iii";
    case TptdCase::iv:
      return "iv";
    case TptdCase::v:
      return "v";
    case TptdCase::impossible:
      break;
  }
  return "impossible";
}

}  // namespace tptd
