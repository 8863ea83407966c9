#pragma once
// Shared by the movie tests: what libavformat reads back from a movie file.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <cstdint>
#include <string>

namespace vg::testing {

struct MovieProbe {
    int packets = 0;  // of the video stream: one per frame
    AVCodecID codec = AV_CODEC_ID_NONE;
    int width = 0, height = 0;
    int profile = 0;     // codec profile, e.g. FF_PROFILE_H264_HIGH
    double seconds = 0;  // end of the last packet (pts + duration)
};

// Nothing (zero packets) when the file cannot be opened or has no video stream.
inline MovieProbe probe_movie(const std::string& path) {
    MovieProbe p;
    AVFormatContext* ctx = nullptr;
    if (avformat_open_input(&ctx, path.c_str(), nullptr, nullptr) < 0) return p;
    avformat_find_stream_info(ctx, nullptr);
    const int video = av_find_best_stream(ctx, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (video >= 0) {
        p.codec = ctx->streams[video]->codecpar->codec_id;
        p.width = ctx->streams[video]->codecpar->width;
        p.height = ctx->streams[video]->codecpar->height;
        p.profile = ctx->streams[video]->codecpar->profile;
        AVPacket* pkt = av_packet_alloc();
        std::int64_t end = 0;
        while (av_read_frame(ctx, pkt) >= 0) {
            if (pkt->stream_index == video) {
                ++p.packets;
                end = std::max(end, pkt->pts + pkt->duration);
            }
            av_packet_unref(pkt);
        }
        av_packet_free(&pkt);
        p.seconds = static_cast<double>(end) * av_q2d(ctx->streams[video]->time_base);
    }
    avformat_close_input(&ctx);
    return p;
}

}  // namespace vg::testing
