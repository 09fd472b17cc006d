// SPDX-License-Identifier: MIT
// balance_loop: the self_balancing app's Verilator model, stepped one IMU sample at a time for the closed loop
// (robobench.sim.balance).
//
// Python sends each sample's two bytes (the tilt's integer and decimal parts, as the IMU's microcontroller
// sends them); this program shifts them out on imu_rx as 8N1 serial at the baud rate, back to back, then runs
// until the sample period is over, and hands back what each motor's driver did meanwhile: the cycles its PWM
// was high, signed by its direction pin (1 forward), so Python can average the bridge's output.
//
// Command line: clk_hz baud
// stdin, per request: 'S', integer byte, decimal byte, little-endian uint32 cycles of the sample period; or 'Q'.
// stdout, per request: uint64 cycle count so far, int64 signed high cycles of motor 0 and of motor 1, uint8 led.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "Vself_balancing.h"
#include "Vself_balancing___024root.h"
#include "verilated.h"

// The model's own evaluation, which Vself_balancing::eval() runs after its per-call housekeeping (a deleter's lock and an
// end-of-evaluation message queue, both for threads and $display, which this design and harness never use): a
// tenth of the loop's time. eval() runs once first, which also initializes the model.
void Vself_balancing___024root___eval(Vself_balancing___024root* vlSelf);

namespace {

class Loop {
  public:
    Loop(uint32_t clk_hz, uint32_t baud) : bit_cycles_(clk_hz / baud), model_(std::make_unique<Vself_balancing>(&context_)) {
        model_->imu_rx = 1;
        model_->clk = 0;
        model_->eval();
    }

    void sample(uint8_t integer, uint8_t decimal, uint32_t cycles) {
        driven_[0] = driven_[1] = 0;
        uint32_t spent = 0;
        for (uint8_t byte : {integer, decimal}) {
            for (int bit = -1; bit <= 8; ++bit) {  // start bit, 8 data bits LSB first, stop bit
                const int level = bit < 0 ? 0 : bit == 8 ? 1 : (byte >> bit) & 1;
                for (uint32_t k = 0; k < bit_cycles_; ++k, ++spent) cycle(level);
            }
        }
        for (; spent < cycles; ++spent) cycle(1);
    }

    void report() {
        put(cycles_);
        put(driven_[0]);
        put(driven_[1]);
        put(uint8_t(model_->led));
        std::fflush(stdout);
    }

  private:
    void cycle(int rx) {
        model_->imu_rx = rx;
        model_->clk = 1;
        Vself_balancing___024root___eval(model_->rootp);
        model_->clk = 0;
        Vself_balancing___024root___eval(model_->rootp);
        ++cycles_;
        for (int motor = 0; motor < 2; ++motor) {
            if ((model_->motor_pwm >> motor) & 1) driven_[motor] += ((model_->motor_dir >> motor) & 1) ? 1 : -1;
        }
    }

    template <typename T>
    static void put(T value) {
        std::fwrite(&value, sizeof value, 1, stdout);
    }

    const uint32_t bit_cycles_;
    VerilatedContext context_;
    std::unique_ptr<Vself_balancing> model_;
    uint64_t cycles_ = 0;
    int64_t driven_[2] = {0, 0};
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s clk_hz baud\n", argv[0]);
        return 2;
    }
    Loop loop(uint32_t(std::strtoul(argv[1], nullptr, 10)), uint32_t(std::strtoul(argv[2], nullptr, 10)));
    for (;;) {
        const int request = std::fgetc(stdin);
        if (request == 'S') {
            uint8_t bytes[2];
            uint32_t cycles = 0;
            if (std::fread(bytes, 1, 2, stdin) != 2 || std::fread(&cycles, sizeof cycles, 1, stdin) != 1) return 3;
            loop.sample(bytes[0], bytes[1], cycles);
        } else if (request == 'Q' || request == EOF) {
            return 0;
        } else {
            std::fprintf(stderr, "balance_loop: unknown request %d\n", request);
            return 3;
        }
        loop.report();
    }
}
