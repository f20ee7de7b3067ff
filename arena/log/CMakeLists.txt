# arena/log: the match log (docs/log-format.md), its sinks (plain or zstd-compressed), the reader
# of both forms and the play part of a frame line.
arena_room(log
  SOURCES
    log_compression.cpp
    zstd_compressor.cpp
    log_input.cpp
    log_sink.cpp
    play_log.cpp
    match_log.cpp
    log_stream.cpp
  LINKS arena_io)
target_link_libraries(arena_log PRIVATE PkgConfig::ZSTD)
