// SPDX-License-Identifier: MIT
// follower_loop: the follower's Verilator model, stepped frame by frame for the closed loop (robobench sim).
//
// Python (robobench.sim.rtl) sends each camera's frame as the sensor's bytes at the app's resolution; this
// program plays them on the cameras' pins as an OV7670 whose 640x480 source shows each app pixel as a
// SCALE x SCALE block, with the blanking given on the command line (the compressed timing, see the module
// docstring of robobench.sim.rtl), all cameras in step. PCLK is XCLK inverted (the sensor's PCLK follows the
// XCLK the FPGA gives it), so the sensor changes its pins on the system clock's rising edge and the FPGA
// samples them on the falling one. The GoPiGo3 link's pins are decoded every cycle in SPI mode 0 (MOSI sampled
// on SCK rising, a message per chip-select low), and the messages go back with the cycle they ended on.
//
// Command line: cameras width height scale h_blank vsync_lines back_porch_lines front_porch_lines
//   dropped_line_bytes. Blanking is in pixel times (two PCLKs) and lines; dropped_line_bytes > 0 shortens the
//   source lines ov7670_capture drops (all but every SCALE-th, from the first) to that many bytes, 0 plays them
//   whole.
// stdin, per request: 'F' then cameras x height x 2 width bytes (camera 0 first), or 'I' then a little-endian
//   uint32 of cycles to run with the cameras idle, or 'Q' to stop.
// stdout, per request: uint64 cycle count so far, uint32 messages, then per message uint64 cycle, uint32
//   length, its bytes; then uint8 led. All little-endian.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "Vfollower.h"
#include "Vfollower___024root.h"
#include "verilated.h"

// The model's own evaluation, which Vfollower::eval() runs after its per-call housekeeping (a deleter's lock and an
// end-of-evaluation message queue, both for threads and $display, which this design and harness never use): a
// tenth of the loop's time. eval() runs once first, which also initializes the model.
void Vfollower___024root___eval(Vfollower___024root* vlSelf);

namespace {

struct Message {
    uint64_t cycle;
    std::vector<uint8_t> bytes;
};

class Loop {
  public:
    Loop(int cameras, int width, int height, int scale, int h_blank, int vsync_lines, int back_porch,
         int front_porch, int dropped_line_bytes)
        : cameras_(cameras), width_(width), height_(height), scale_(scale), h_blank_(h_blank),
          vsync_lines_(vsync_lines), back_porch_(back_porch), front_porch_(front_porch),
          dropped_line_bytes_(dropped_line_bytes),
          all_pclk_((1u << cameras) - 1u), model_(std::make_unique<Vfollower>(&context_)) {
        model_->btn = 0;
        model_->cam_vsync = 0;
        model_->cam_href = 0;
        model_->cam_d = 0;
        model_->clk = 0;
        model_->cam_pclk = all_pclk_;
        model_->eval();
    }

    // One system clock cycle with the cameras' pins set to vsync, href and d (every camera the same pins but d):
    // the sensor changes them while the clocks are low, the FPGA samples them on the rising edge.
    void cycle(uint32_t vsync, uint32_t href, uint32_t d) {
        model_->clk = 0;
        model_->cam_pclk = 0;
        model_->cam_vsync = vsync;
        model_->cam_href = href;
        model_->cam_d = d;
        Vfollower___024root___eval(model_->rootp);
        model_->clk = 1;
        model_->cam_pclk = all_pclk_;
        Vfollower___024root___eval(model_->rootp);
        ++cycles_;
        watch_spi();
    }

    void idle(uint64_t count) {
        for (uint64_t k = 0; k < count; ++k) cycle(0, 0, 0);
    }

    // One frame: each camera's bytes, height rows of 2 * width, camera after camera.
    void frame(const std::vector<uint8_t>& data) {
        const uint32_t all = all_pclk_;
        const int source_line = 2 * width_ * scale_;
        const int line_pclks = source_line + 2 * h_blank_;
        idle_with(all, 0, uint64_t(vsync_lines_) * line_pclks);
        idle(uint64_t(back_porch_) * line_pclks);
        const size_t camera_bytes = size_t(height_) * 2 * width_;
        for (int row = 0; row < height_ * scale_; ++row) {
            const size_t row_start = size_t(row / scale_) * 2 * width_;
            const int line_bytes = (row % scale_ == 0 || dropped_line_bytes_ == 0) ? source_line : dropped_line_bytes_;
            for (int byte = 0; byte < line_bytes; ++byte) {
                const size_t at = row_start + size_t(byte / (2 * scale_)) * 2 + (byte & 1);
                uint32_t d = 0;
                for (int camera = 0; camera < cameras_; ++camera)
                    d |= uint32_t(data[camera * camera_bytes + at]) << (8 * camera);
                cycle(0, all, d);
            }
            idle(2 * h_blank_);
        }
        idle(uint64_t(front_porch_) * line_pclks);
    }

    void report() {
        put(cycles_);
        put(uint32_t(messages_.size()));
        for (const Message& message : messages_) {
            put(message.cycle);
            put(uint32_t(message.bytes.size()));
            std::fwrite(message.bytes.data(), 1, message.bytes.size(), stdout);
        }
        put(uint8_t(model_->led));
        std::fflush(stdout);
        messages_.clear();
    }

    size_t frame_bytes() const { return size_t(cameras_) * height_ * 2 * width_; }

  private:
    void idle_with(uint32_t vsync, uint32_t href, uint64_t count) {
        for (uint64_t k = 0; k < count; ++k) cycle(vsync, href, 0);
    }

    void watch_spi() {
        const bool cs_n = model_->spi_cs_n, sck = model_->spi_sck;
        if (!cs_n && last_cs_n_) {
            bits_ = 0;
            current_.clear();
        }
        if (!cs_n && sck && !last_sck_) {
            shift_ = uint8_t(shift_ << 1 | model_->spi_mosi);
            if (++bits_ == 8) {
                current_.push_back(shift_);
                bits_ = 0;
            }
        }
        if (cs_n && !last_cs_n_) messages_.push_back({cycles_, current_});
        last_cs_n_ = cs_n;
        last_sck_ = sck;
    }

    template <typename T>
    static void put(T value) {
        std::fwrite(&value, sizeof value, 1, stdout);
    }

    const int cameras_, width_, height_, scale_, h_blank_, vsync_lines_, back_porch_, front_porch_,
        dropped_line_bytes_;
    const uint32_t all_pclk_;
    VerilatedContext context_;
    std::unique_ptr<Vfollower> model_;
    uint64_t cycles_ = 0;
    bool last_cs_n_ = true, last_sck_ = false;
    int bits_ = 0;
    uint8_t shift_ = 0;
    std::vector<uint8_t> current_;
    std::vector<Message> messages_;
};

bool read_exactly(void* into, size_t size) { return std::fread(into, 1, size, stdin) == size; }

}  // namespace

int main(int argc, char** argv) {
    if (argc != 10) {
        std::fprintf(stderr,
                     "usage: %s cameras width height scale h_blank vsync_lines back_porch_lines front_porch_lines "
                     "dropped_line_bytes\n",
                     argv[0]);
        return 2;
    }
    int n[9];
    for (int k = 0; k < 9; ++k) n[k] = std::atoi(argv[k + 1]);
    Loop loop(n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8]);
    std::vector<uint8_t> data(loop.frame_bytes());
    for (;;) {
        const int request = std::fgetc(stdin);
        if (request == 'F') {
            if (!read_exactly(data.data(), data.size())) return 3;
            loop.frame(data);
        } else if (request == 'I') {
            uint32_t count = 0;
            if (!read_exactly(&count, sizeof count)) return 3;
            loop.idle(count);
        } else if (request == 'Q' || request == EOF) {
            return 0;
        } else {
            std::fprintf(stderr, "follower_loop: unknown request %d\n", request);
            return 3;
        }
        loop.report();
    }
}
