// The engine's instantiations for the calendars the generator can use (the choice: generate/ls.cpp).
#include "generate/ls/calendar_queue.hpp"
#include "generate/ls/engine_impl.hpp"

namespace granpack::ls {

template class Engine<BinaryHeapCalendar>;
template class Engine<CalendarQueue>;

}  // namespace granpack::ls
