// Mach bands, as numbers: the intensity profile along an image row, its first derivative (slope
// breaks at polygon edges), where the covering polygon changes along the row, and the perceived
// brightness of a lateral-inhibition model (a difference of Gaussians added to the signal).
// Pure functions; the Mach-band panel plots them.
#pragma once

#include "shadestep/render.hpp"

#include <cmath>
#include <span>
#include <vector>

namespace shadestep::ui {

// Luminance of an 8-bit colour in [0, 1] (Rec. 601 weights), or one channel (0 R, 1 G, 2 B).
double luminance(const Rgba8& c, int channel = -1);
// The row y of an image, left to right.
std::vector<double> row_profile(const Framebuffer& image, int y, int channel = -1);
// Forward difference d[i] = v[i+1] - v[i] (n - 1 values; d[i] belongs between samples i and i+1).
std::vector<double> derivative(std::span<const double> v);
// A normalized Gaussian kernel of radius ceil(3 sigma); sigma <= 0 gives {1}.
std::vector<double> gaussian_kernel(double sigma);
// Convolution with a symmetric odd-length kernel, edges clamped (the border value repeats).
std::vector<double> convolve(std::span<const double> v, std::span<const double> kernel);

// Lateral inhibition: P = C + k (C - S), C and S the signal blurred with the centre and surround
// Gaussians. A constant signal is seen as itself; across a step, P overshoots on the bright side
// and undershoots on the dark side: the Mach bands.
struct LateralInhibition {
    double sigma_center = 0.0;    // receptive-field centre, pixels (0: the sample itself)
    double sigma_surround = 8.0;  // inhibiting surround, pixels
    double strength = 0.6;        // k
};
std::vector<double> perceived_brightness(std::span<const double> v, const LateralInhibition& model);
// With sigma_center = 0: the overshoot of P above b at the first bright sample of a step from a
// (samples < s) to b (samples >= s), far from the borders: k (b - a) (1 - W), W = sum_{j >= 0} g_j
// of the surround kernel g.
double step_overshoot(double a, double b, const LateralInhibition& model);

// Columns x (1 .. width-1) where the polygon that owns the pixel on screen changes between x-1
// and x along row y (owner = the last depth-passing fragment's polygon; uncovered counts as none).
std::vector<int> polygon_edges(const Recording& recording, int y, int width);

// A line across the image in window coordinates (x right, y up; pixel (x, y) is the square
// [x, x+1) x [y, y+1)), from a to b: the Mach profile along a line the user drags.
struct ProfileLine {
    double ax = 0, ay = 0, bx = 0, by = 0;
    double length() const { return std::hypot(bx - ax, by - ay); }
};
// The pixels the line's samples fall in: n = ceil(length) + 1 samples (at least 2) evenly from a
// to b, about one per pixel, each clamped into the image.
struct LinePixel {
    int x = 0, y = 0;
};
std::vector<LinePixel> line_pixels(const ProfileLine& line, int width, int height);
// The intensity at those samples.
std::vector<double> line_profile(const Framebuffer& image, const ProfileLine& line, int channel = -1);
// Sample indices i (1 .. n-1) where the polygon that owns the pixel changes between samples i-1
// and i (the same owner rule as polygon_edges).
std::vector<int> line_polygon_edges(const Recording& recording, const ProfileLine& line, int width, int height);

// A plotted curve, in screen units, x strictly increasing (a profile: one sample per x).
struct PlotPoint {
    float x = 0, y = 0;
};
// Drops the points a straight segment can stand in for: every input point stays within
// `tolerance` (vertically) of the polyline left, whose first and last points are the input's.
// Runs where the intensity is constant or linear collapse to one segment, so the plot costs a
// renderer (llvmpipe fills each segment's triangles on the CPU) what the picture needs, not one
// segment per sample; a slope break (the Mach bands' cause) always keeps its corner.
// A point whose x does not increase is kept.
void simplify_polyline(std::vector<PlotPoint>* points, float tolerance);

// The deck's synthetic bands: a dark plateau, a linear ramp, a bright plateau (n samples).
std::vector<double> bands_ramp(int n, double low = 0.2, double high = 0.8);
// `steps` equal steps from low to high (a staircase, as the deck's Mach-band figure).
std::vector<double> bands_steps(int n, int steps, double low = 0.15, double high = 0.85);

// A piecewise-linear shape over [0, n] in sample units (sample i is the cell [i, i+1)): x does
// not decrease, two breakpoints at one x are a step (a riser). The Mach panel draws a synthetic
// strip and its intensity curve from the same shape, so the strip's steps and knees are where the
// plot's are.
struct Breakpoint {
    double x = 0, y = 0;
};
// The shape's value at x (at a riser: the right-hand value; outside [first x, last x]: the end's).
double shape_at(std::span<const Breakpoint> shape, double x);

// The Mach panel's synthetic bands: kBandsSamples samples whatever the panel's
// width, so the model's sigmas (in samples, as along a row) are a visible part of the strip; the
// ramp rises over the middle fifth (0.4 n .. 0.6 n, about 2.4 surround sigmas at the default
// model), short enough for its knees' bands to stand out of the curve; the staircase has `steps`
// equal steps, each riser at a cell boundary (the samples are bands_steps).
constexpr int kBandsSamples = 96;
struct SyntheticBands {
    std::vector<Breakpoint> shape;  // what the strip shows and the intensity curve draws
    std::vector<double> samples;    // its value at the cell centres, the model's input
};
SyntheticBands synthetic_bands(bool staircase, int steps, int n = kBandsSamples);

}  // namespace shadestep::ui
