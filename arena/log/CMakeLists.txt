# arena/log: the match log (docs/log-format.md), its sinks and the play part of a frame line.
arena_room(log
  SOURCES
    log_sink.cpp
    play_log.cpp
    match_log.cpp
    log_stream.cpp
  LINKS arena_io)
