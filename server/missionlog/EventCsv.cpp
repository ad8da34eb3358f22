#include "server/missionlog/EventCsv.hpp"

#include "server/recording/CsvText.hpp"

namespace scorpion::server::missionlog {

std::string EventCsv::header() {
  return "t_utc_us,t_mono_ns,kind,code,severity,detail,who,message\n";
}

void EventCsv::append_row(std::string& out, const Event& e) {
  using recording::CsvText;
  CsvText::integer(out, e.t_utc_us);
  out += ',';
  CsvText::integer(out, e.t_mono_ns);
  for (const std::string* f : {&e.kind, &e.code, &e.severity, &e.detail, &e.who, &e.message}) {
    out += ',';
    CsvText::field(out, *f);
  }
  out += '\n';
}

}  // namespace scorpion::server::missionlog
