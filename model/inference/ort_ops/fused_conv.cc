// ONNX Runtime custom-op library: DCNv2, 3-D and wide 3x3 convolutions as CPU kernels (AVX2 + FMA).
//
// Why: ONNX Runtime's own DeformConv builds a scalar NCHW im2col of the whole view, then calls a GEMM; on a 2-core
// AMD Zen 3 it ran ResNet-101-DCN's 3x3 at 96-133 GFLOP/s against ~190 for a plain 3x3 Conv of the same shape, the
// largest loss of the paper network's frame. Its 3-D Conv is an im2col and a GEMM too (94-150 GFLOP/s there).
// Both here are an implicit GEMM: the input is transposed once to channels-last, then per work item (a tile of
// output positions sized so that its samples and accumulator stay in L2) and per tap, each position's input row is
// gathered (DCN: a blend of four contiguous channel rows, the bilinear sample; Conv: a copy of the shifted row),
// and a 6x16 FMA micro-kernel multiplies the tile by the tap's weights, packed once in 16-output-channel panels.
// The FPN's 3x3 convolutions (512 -> 512 at 1/8 scale: a quarter of the frame's FLOPs) already run at the CPU's peak
// in ONNX Runtime; Winograd F(2x2, 3x3) on the same micro-kernel needs 16/36 of their multiplies.
//
// Ops, domain "ai.m2occ" (m2occ.model.inference.ort_ops rewrites only the nodes they compute; anything else is
// refused with an error status):
//   DeformConv  the inputs, attributes and output of ONNX's DeformConv (opset 19): X [N, C, H, W], W [M, C, kH, kW],
//               offset [N, 2*kH*kW, oH, oW] ((dy, dx) per tap), B [M] (optional), mask [N, kH*kW, oH, oW]
//               (optional) -> Y [N, M, oH, oW]; group = offset_group = 1, M % 16 == 0. A sample outside the input
//               (h <= -1, h >= H, w <= -1, w >= W) is 0, and each of its corners outside contributes 0, as in
//               ONNX's and torchvision's definition.
//   Conv3d      ONNX's Conv on X [N, C, D, H, W], W [M, C, kD, kH, kW], B [M] (optional): group 1, stride 1,
//               dilation 1, pads that keep the size, M % 16 == 0.
//   Conv2dWinograd  ONNX's Conv on X [N, C, H, W], W [M, C, 3, 3], B [M] (optional): stride 1, pad 1, group 1,
//               M % 16 == 0, C % 8 == 0; Winograd F(2x2, 3x3) (below).
//
// Built by scripts/build_ort_ops.sh against ONNX Runtime's C API header (API version 17 or later: ParallelFor).

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "onnxruntime_c_api.h"

namespace {

const OrtApi* g_api = nullptr;
constexpr int kMr = 6;    // pixels per micro-tile (rows of the micro-kernel)
constexpr int kNr = 16;   // output channels per panel (two AVX2 vectors)

// n floats, 64-byte aligned, inside buf (resized to hold them; the vector's own start is only 16-byte aligned).
float* aligned_in(std::vector<float>* buf, size_t n) {
  buf->resize(n + 16);
  return reinterpret_cast<float*>((reinterpret_cast<uintptr_t>(buf->data()) + 63) & ~static_cast<uintptr_t>(63));
}

struct Attrs {
  int64_t stride_h = 1, stride_w = 1, pad_t = 0, pad_l = 0, pad_b = 0, pad_r = 0, dil_h = 1, dil_w = 1;
  int64_t group = 1, offset_group = 1;
};

struct Kernel {
  Attrs a;                               // the 2-D attributes (DeformConv reads these) and group
  std::vector<int64_t> pads, strides, dilations;  // as given (the Conv kernels read these)
  // W in the op's own layout, made at kernel creation when it is a constant initializer (every graph m2occ
  // exports); else per call. DeformConv and Conv3d: panels; Conv2dWinograd: U.
  std::vector<float> packed_storage;
  float* packed = nullptr;
  int64_t packed_m = 0, packed_k = 0;
  // Conv2dWinograd: G g G^T of a constant W, packed per transform point (16 of them)
  float* wino = nullptr;
  int64_t wino_m = 0, wino_c = 0;
};

// One call's shapes and pointers, shared by the parallel work items.
struct Problem {
  int64_t N, C, H, W, M, kH, kW, oH, oW, K;  // K = kH * kW * C, the GEMM depth (tap-major, channel-minor)
  const Attrs* a;
  const float* x_nhwc;   // [N, H, W, C]
  const float* offset;   // [N, 2*kH*kW, oH, oW]
  const float* mask;     // [N, kH*kW, oH, oW] or null
  const float* bias;     // [M] or null
  const float* w_packed; // [M/16][K][16]
  float* y;              // [N, M, oH, oW]
  int64_t tile;           // pixels per work item, a multiple of 6
  int64_t tiles_per_view;
};

// c[6][16] (row stride ldc) += A[6 rows, stride lda][0..K) x B[K][16]; A row r at a + r * lda.
inline void micro_kernel(const float* a, int64_t lda, const float* b, int64_t K, float* c, int64_t ldc) {
  __m256 c00 = _mm256_loadu_ps(c), c01 = _mm256_loadu_ps(c + 8);
  __m256 c10 = _mm256_loadu_ps(c + ldc), c11 = _mm256_loadu_ps(c + ldc + 8);
  __m256 c20 = _mm256_loadu_ps(c + 2 * ldc), c21 = _mm256_loadu_ps(c + 2 * ldc + 8);
  __m256 c30 = _mm256_loadu_ps(c + 3 * ldc), c31 = _mm256_loadu_ps(c + 3 * ldc + 8);
  __m256 c40 = _mm256_loadu_ps(c + 4 * ldc), c41 = _mm256_loadu_ps(c + 4 * ldc + 8);
  __m256 c50 = _mm256_loadu_ps(c + 5 * ldc), c51 = _mm256_loadu_ps(c + 5 * ldc + 8);
  const float *a0 = a, *a1 = a + lda, *a2 = a + 2 * lda, *a3 = a + 3 * lda, *a4 = a + 4 * lda, *a5 = a + 5 * lda;
  for (int64_t k = 0; k < K; ++k) {
    const __m256 b0 = _mm256_load_ps(b + k * kNr);
    const __m256 b1 = _mm256_load_ps(b + k * kNr + 8);
    __m256 v = _mm256_broadcast_ss(a0 + k);
    c00 = _mm256_fmadd_ps(v, b0, c00); c01 = _mm256_fmadd_ps(v, b1, c01);
    v = _mm256_broadcast_ss(a1 + k);
    c10 = _mm256_fmadd_ps(v, b0, c10); c11 = _mm256_fmadd_ps(v, b1, c11);
    v = _mm256_broadcast_ss(a2 + k);
    c20 = _mm256_fmadd_ps(v, b0, c20); c21 = _mm256_fmadd_ps(v, b1, c21);
    v = _mm256_broadcast_ss(a3 + k);
    c30 = _mm256_fmadd_ps(v, b0, c30); c31 = _mm256_fmadd_ps(v, b1, c31);
    v = _mm256_broadcast_ss(a4 + k);
    c40 = _mm256_fmadd_ps(v, b0, c40); c41 = _mm256_fmadd_ps(v, b1, c41);
    v = _mm256_broadcast_ss(a5 + k);
    c50 = _mm256_fmadd_ps(v, b0, c50); c51 = _mm256_fmadd_ps(v, b1, c51);
  }
  _mm256_storeu_ps(c, c00); _mm256_storeu_ps(c + 8, c01);
  _mm256_storeu_ps(c + ldc, c10); _mm256_storeu_ps(c + ldc + 8, c11);
  _mm256_storeu_ps(c + 2 * ldc, c20); _mm256_storeu_ps(c + 2 * ldc + 8, c21);
  _mm256_storeu_ps(c + 3 * ldc, c30); _mm256_storeu_ps(c + 3 * ldc + 8, c31);
  _mm256_storeu_ps(c + 4 * ldc, c40); _mm256_storeu_ps(c + 4 * ldc + 8, c41);
  _mm256_storeu_ps(c + 5 * ldc, c50); _mm256_storeu_ps(c + 5 * ldc + 8, c51);
}

// dst[0..C) = sum of the four corners' channel rows, each weighted (0 where a corner is outside the input).
inline void blend(const float* img /*[H, W, C]*/, int64_t H, int64_t W, int64_t C, float h, float w, float m,
                  float* dst) {
  if (!(h > -1.f && h < static_cast<float>(H) && w > -1.f && w < static_cast<float>(W)) || m == 0.f) {
    std::memset(dst, 0, sizeof(float) * C);
    return;
  }
  const int64_t y0 = static_cast<int64_t>(std::floor(h)), x0 = static_cast<int64_t>(std::floor(w));
  const float lh = h - static_cast<float>(y0), lw = w - static_cast<float>(x0);
  const float hh = 1.f - lh, hw = 1.f - lw;
  float wt[4] = {hh * hw * m, hh * lw * m, lh * hw * m, lh * lw * m};
  const float* src[4];
  const int64_t ys[4] = {y0, y0, y0 + 1, y0 + 1}, xs[4] = {x0, x0 + 1, x0, x0 + 1};
  for (int i = 0; i < 4; ++i) {
    const bool inside = ys[i] >= 0 && ys[i] < H && xs[i] >= 0 && xs[i] < W;
    src[i] = inside ? img + (ys[i] * W + xs[i]) * C : img;
    if (!inside) wt[i] = 0.f;
  }
  const __m256 w0 = _mm256_set1_ps(wt[0]), w1 = _mm256_set1_ps(wt[1]), w2 = _mm256_set1_ps(wt[2]),
               w3 = _mm256_set1_ps(wt[3]);
  int64_t c = 0;
  for (; c + 8 <= C; c += 8) {
    __m256 v = _mm256_mul_ps(w0, _mm256_loadu_ps(src[0] + c));
    v = _mm256_fmadd_ps(w1, _mm256_loadu_ps(src[1] + c), v);
    v = _mm256_fmadd_ps(w2, _mm256_loadu_ps(src[2] + c), v);
    v = _mm256_fmadd_ps(w3, _mm256_loadu_ps(src[3] + c), v);
    _mm256_storeu_ps(dst + c, v);
  }
  for (; c < C; ++c) dst[c] = wt[0] * src[0][c] + wt[1] * src[1][c] + wt[2] * src[2][c] + wt[3] * src[3][c];
}

// 8x8 block of floats: dst[j * lds + i] = src[i * lss + j].
inline void transpose8(const float* src, int64_t lss, float* dst, int64_t lds) {
  __m256 r0 = _mm256_loadu_ps(src), r1 = _mm256_loadu_ps(src + lss), r2 = _mm256_loadu_ps(src + 2 * lss),
         r3 = _mm256_loadu_ps(src + 3 * lss), r4 = _mm256_loadu_ps(src + 4 * lss), r5 = _mm256_loadu_ps(src + 5 * lss),
         r6 = _mm256_loadu_ps(src + 6 * lss), r7 = _mm256_loadu_ps(src + 7 * lss);
  __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1), t2 = _mm256_unpacklo_ps(r2, r3),
         t3 = _mm256_unpackhi_ps(r2, r3), t4 = _mm256_unpacklo_ps(r4, r5), t5 = _mm256_unpackhi_ps(r4, r5),
         t6 = _mm256_unpacklo_ps(r6, r7), t7 = _mm256_unpackhi_ps(r6, r7);
  r0 = _mm256_shuffle_ps(t0, t2, 0x44); r1 = _mm256_shuffle_ps(t0, t2, 0xEE);
  r2 = _mm256_shuffle_ps(t1, t3, 0x44); r3 = _mm256_shuffle_ps(t1, t3, 0xEE);
  r4 = _mm256_shuffle_ps(t4, t6, 0x44); r5 = _mm256_shuffle_ps(t4, t6, 0xEE);
  r6 = _mm256_shuffle_ps(t5, t7, 0x44); r7 = _mm256_shuffle_ps(t5, t7, 0xEE);
  _mm256_storeu_ps(dst, _mm256_permute2f128_ps(r0, r4, 0x20));
  _mm256_storeu_ps(dst + lds, _mm256_permute2f128_ps(r1, r5, 0x20));
  _mm256_storeu_ps(dst + 2 * lds, _mm256_permute2f128_ps(r2, r6, 0x20));
  _mm256_storeu_ps(dst + 3 * lds, _mm256_permute2f128_ps(r3, r7, 0x20));
  _mm256_storeu_ps(dst + 4 * lds, _mm256_permute2f128_ps(r0, r4, 0x31));
  _mm256_storeu_ps(dst + 5 * lds, _mm256_permute2f128_ps(r1, r5, 0x31));
  _mm256_storeu_ps(dst + 6 * lds, _mm256_permute2f128_ps(r2, r6, 0x31));
  _mm256_storeu_ps(dst + 7 * lds, _mm256_permute2f128_ps(r3, r7, 0x31));
}

// dst[s * lds + c] = src[c * lss + s] for c < rows, s < cols (8x8 blocks, scalar edges).
void transpose(const float* src, int64_t lss, float* dst, int64_t lds, int64_t rows, int64_t cols) {
  const int64_t r8 = rows / 8 * 8, c8 = cols / 8 * 8;
  for (int64_t c = 0; c < r8; c += 8) {
    for (int64_t s = 0; s < c8; s += 8) transpose8(src + c * lss + s, lss, dst + s * lds + c, lds);
    for (int64_t s = c8; s < cols; ++s)
      for (int64_t i = c; i < c + 8; ++i) dst[s * lds + i] = src[i * lss + s];
  }
  for (int64_t c = r8; c < rows; ++c)
    for (int64_t s = 0; s < cols; ++s) dst[s * lds + c] = src[c * lss + s];
}

// Cacc[tile][M] += A[rows][kblock] x (the weights' rows k0 .. k0 + kblock of every 16-channel panel).
inline void tile_gemm(const float* A, int64_t rows, int64_t kblock, const float* w_packed, int64_t K, int64_t k0,
                      int64_t M, float* Cacc) {
  for (int64_t j = 0; j < M / kNr; ++j) {
    const float* B = w_packed + (j * K + k0) * kNr;
    for (int64_t r0 = 0; r0 < rows; r0 += kMr) micro_kernel(A + r0 * kblock, kblock, B, kblock, Cacc + r0 * M + j * kNr, M);
  }
}

// Y[m][i] = Cacc[i][m] + bias[m] for the tile's count positions (Y: the tile's first position, row stride P).
inline void write_tile(const float* Cacc, int64_t count, int64_t M, const float* bias, float* Y, int64_t P) {
  transpose(Cacc, M, Y, P, count, M);
  if (bias != nullptr)
    for (int64_t m = 0; m < M; ++m) {
      const float b = bias[m];
      for (int64_t i = 0; i < count; ++i) Y[m * P + i] += b;
    }
}

// One work item: p.tile consecutive output pixels of one view, all output channels. Per tap, the tile's samples
// A_t [tile][C] (L2-sized) are multiplied by that tap's weight panels (16 KB each at C = 256: L1) into the tile's
// accumulator [tile][M]; the weights are read from L3 once per tile, not once per 6 pixels.
void run_tile(void* user, size_t item) {
  const Problem& p = *static_cast<const Problem*>(user);
  const int64_t n = static_cast<int64_t>(item) / p.tiles_per_view;
  const int64_t p0 = (static_cast<int64_t>(item) % p.tiles_per_view) * p.tile;
  const int64_t P = p.oH * p.oW, taps = p.kH * p.kW;
  const int64_t count = std::min<int64_t>(p.tile, P - p0);
  thread_local std::vector<float> a_buf, c_buf;
  a_buf.assign(static_cast<size_t>(p.tile * p.C), 0.f);
  c_buf.assign(static_cast<size_t>(p.tile * p.M), 0.f);
  float* A = a_buf.data();  // [tile][C]: row i = pixel p0 + i, one tap's samples
  float* Cacc = c_buf.data();  // [tile][M]
  const float* img = p.x_nhwc + n * p.H * p.W * p.C;
  const float* off = p.offset + n * 2 * taps * P;
  const float* msk = p.mask ? p.mask + n * taps * P : nullptr;
  const int64_t rows_used = (count + kMr - 1) / kMr * kMr;
  for (int64_t t = 0; t < taps; ++t) {
    const int64_t ky = t / p.kW, kx = t % p.kW;
    for (int64_t i = 0; i < count; ++i) {
      const int64_t q = p0 + i, oy = q / p.oW, ox = q % p.oW;
      const float h = static_cast<float>(oy * p.a->stride_h - p.a->pad_t + ky * p.a->dil_h) + off[(2 * t) * P + q];
      const float w = static_cast<float>(ox * p.a->stride_w - p.a->pad_l + kx * p.a->dil_w) + off[(2 * t + 1) * P + q];
      const float m = msk ? msk[t * P + q] : 1.f;
      blend(img, p.H, p.W, p.C, h, w, m, A + i * p.C);
    }
    tile_gemm(A, rows_used, p.C, p.w_packed, p.K, t * p.C, p.M, Cacc);
  }
  write_tile(Cacc, count, p.M, p.bias, p.y + n * p.M * P + p0, P);
}

// ---- Conv 3x3x3 (any kernel size), stride 1, dilation 1, group 1: the same implicit GEMM, each tap a shifted copy ----

struct Conv3dProblem {
  int64_t N, C, D[3], M, k[3], pad[3], K, S;  // S = D0 * D1 * D2: output = input size (stride 1, "same" padding)
  int64_t taps, group;                        // taps sampled per GEMM block (group * C >= 256 where C is small)
  const float* x_last;                        // [N, S, C]
  const float* w_packed;
  const float* bias;
  float* y;                                   // [N, M, S]
  int64_t tile, tiles_per_view;
};

void run_conv3d_tile(void* user, size_t item) {
  const Conv3dProblem& p = *static_cast<const Conv3dProblem*>(user);
  const int64_t n = static_cast<int64_t>(item) / p.tiles_per_view;
  const int64_t p0 = (static_cast<int64_t>(item) % p.tiles_per_view) * p.tile;
  const int64_t count = std::min<int64_t>(p.tile, p.S - p0);
  const int64_t rows_used = (count + kMr - 1) / kMr * kMr;
  thread_local std::vector<float> a_buf, c_buf;
  a_buf.assign(static_cast<size_t>(p.tile * p.group * p.C), 0.f);
  c_buf.assign(static_cast<size_t>(p.tile * p.M), 0.f);
  float* A = a_buf.data();  // [tile][g * C]: g taps' shifted rows per position
  float* Cacc = c_buf.data();
  const float* img = p.x_last + n * p.S * p.C;
  for (int64_t t0 = 0; t0 < p.taps; t0 += p.group) {
    const int64_t g = std::min(p.group, p.taps - t0), kb = g * p.C;
    for (int64_t i = 0; i < count; ++i) {
      const int64_t q = p0 + i;
      const int64_t z0 = q / (p.D[1] * p.D[2]), z1 = (q / p.D[2]) % p.D[1], z2 = q % p.D[2];
      for (int64_t u = 0; u < g; ++u) {
        const int64_t t = t0 + u;
        const int64_t a0 = z0 + t / (p.k[1] * p.k[2]) - p.pad[0];
        const int64_t a1 = z1 + (t / p.k[2]) % p.k[1] - p.pad[1];
        const int64_t a2 = z2 + t % p.k[2] - p.pad[2];
        float* dst = A + i * kb + u * p.C;
        if (a0 < 0 || a0 >= p.D[0] || a1 < 0 || a1 >= p.D[1] || a2 < 0 || a2 >= p.D[2])
          std::memset(dst, 0, sizeof(float) * p.C);
        else
          std::memcpy(dst, img + ((a0 * p.D[1] + a1) * p.D[2] + a2) * p.C, sizeof(float) * p.C);
      }
    }
    tile_gemm(A, rows_used, kb, p.w_packed, p.K, t0 * p.C, p.M, Cacc);
  }
  write_tile(Cacc, count, p.M, p.bias, p.y + n * p.M * p.S + p0, p.S);
}

struct Transpose {
  const float* x; float* out; int64_t C, HW, chunk;
};

// X [N, C, HW] -> [N, HW, C]; item = (view, chunk of 64 channels).
void transpose_chunk(void* user, size_t item) {
  const Transpose& t = *static_cast<const Transpose*>(user);
  const int64_t chunks = (t.C + t.chunk - 1) / t.chunk;
  const int64_t n = static_cast<int64_t>(item) / chunks, c0 = (static_cast<int64_t>(item) % chunks) * t.chunk;
  const int64_t rows = std::min(t.chunk, t.C - c0);
  transpose(t.x + (n * t.C + c0) * t.HW, t.HW, t.out + n * t.C * t.HW + c0, t.C, rows, t.HW);
}

// packed[j][t * C + c][l] = W[16 j + l][c][t] (t = ky * kW + kx): the weights in panels of 16 output channels.
void pack_weights(const float* w, int64_t M, int64_t C, int64_t taps, float* packed) {
  const int64_t K = taps * C;
  for (int64_t j = 0; j < M / kNr; ++j)
    for (int64_t t = 0; t < taps; ++t)
      for (int64_t c = 0; c < C; ++c)
        for (int64_t l = 0; l < kNr; ++l) packed[(j * K + t * C + c) * kNr + l] = w[((j * kNr + l) * C + c) * taps + t];
}

OrtStatus* error(const std::string& msg) { return g_api->CreateStatus(ORT_INVALID_ARGUMENT, msg.c_str()); }

#define ORT_TRY(expr)                      \
  do {                                     \
    OrtStatus* _s = (expr);                \
    if (_s != nullptr) return _s;          \
  } while (0)

OrtStatus* shape_of(const OrtValue* v, std::vector<int64_t>* dims) {
  OrtTensorTypeAndShapeInfo* info = nullptr;
  ORT_TRY(g_api->GetTensorTypeAndShape(v, &info));
  size_t n = 0;
  OrtStatus* s = g_api->GetDimensionsCount(info, &n);
  if (s == nullptr) {
    dims->assign(n, 0);
    s = g_api->GetDimensions(info, dims->data(), n);
  }
  g_api->ReleaseTensorTypeAndShapeInfo(info);
  return s;
}

OrtStatus* input_data(OrtKernelContext* ctx, size_t i, const OrtValue** v, const float** data) {
  ORT_TRY(g_api->KernelContext_GetInput(ctx, i, v));
  if (*v == nullptr) { *data = nullptr; return nullptr; }
  void* p = nullptr;
  ORT_TRY(g_api->GetTensorMutableData(const_cast<OrtValue*>(*v), &p));
  *data = static_cast<const float*>(p);
  return nullptr;
}

// Y's tensor (dims, rank) and X [N, C, S] copied channels-last [N, S, C] into a buffer of the calling thread, reused
// by every call (no fresh pages per call); *x_last is null where the output is empty.
OrtStatus* output_and_channels_last(OrtKernelContext* ctx, const int64_t* dims, size_t rank, const float* x, int64_t N,
                                    int64_t C, int64_t S, float** y, const float** x_last) {
  OrtValue* vy = nullptr;
  ORT_TRY(g_api->KernelContext_GetOutput(ctx, 0, dims, rank, &vy));
  void* yp = nullptr;
  ORT_TRY(g_api->GetTensorMutableData(vy, &yp));
  *y = static_cast<float*>(yp);
  *x_last = nullptr;
  int64_t out = 1;
  for (size_t d = 0; d < rank; ++d) out *= dims[d];
  if (out == 0 || N * S * C == 0) return nullptr;
  thread_local std::vector<float> buf;
  buf.resize(static_cast<size_t>(N * S * C));
  Transpose tr{x, buf.data(), C, S, 64};
  ORT_TRY(g_api->KernelContext_ParallelFor(ctx, transpose_chunk, static_cast<size_t>(N * ((C + 63) / 64)), 0, &tr));
  *x_last = buf.data();
  return nullptr;
}

// The kernel's weights in panels: packed once at creation when W is a constant initializer, else per call into a
// buffer of the calling thread.
const float* packed_weights(const Kernel* k, const float* w, int64_t M, int64_t C, int64_t taps) {
  if (k->packed != nullptr && k->packed_m == M && k->packed_k == C * taps) return k->packed;
  thread_local std::vector<float> scratch;
  float* out = aligned_in(&scratch, static_cast<size_t>(M * C * taps));
  pack_weights(w, M, C, taps, out);
  return out;
}

OrtStatus* compute(Kernel* k, OrtKernelContext* ctx) {
  const Attrs& a = k->a;
  if (a.group != 1 || a.offset_group != 1) return error("ai.m2occ DeformConv: only group = offset_group = 1");
  size_t n_in = 0;
  ORT_TRY(g_api->KernelContext_GetInputCount(ctx, &n_in));
  const OrtValue *vx, *vw, *voff, *vb = nullptr, *vm = nullptr;
  const float *x, *w, *off, *bias = nullptr, *mask = nullptr;
  ORT_TRY(input_data(ctx, 0, &vx, &x));
  ORT_TRY(input_data(ctx, 1, &vw, &w));
  ORT_TRY(input_data(ctx, 2, &voff, &off));
  if (n_in > 3) ORT_TRY(input_data(ctx, 3, &vb, &bias));
  if (n_in > 4) ORT_TRY(input_data(ctx, 4, &vm, &mask));
  std::vector<int64_t> xs, ws, os;
  ORT_TRY(shape_of(vx, &xs));
  ORT_TRY(shape_of(vw, &ws));
  ORT_TRY(shape_of(voff, &os));
  if (xs.size() != 4 || ws.size() != 4 || os.size() != 4) return error("ai.m2occ DeformConv: X, W, offset must be 4-D");
  Problem p{};
  p.N = xs[0]; p.C = xs[1]; p.H = xs[2]; p.W = xs[3];
  p.M = ws[0]; p.kH = ws[2]; p.kW = ws[3];
  if (ws[1] != p.C) return error("ai.m2occ DeformConv: W's input channels differ from X's");
  if (p.M % kNr != 0) return error("ai.m2occ DeformConv: output channels must be a multiple of 16");
  p.oH = (p.H + a.pad_t + a.pad_b - (a.dil_h * (p.kH - 1) + 1)) / a.stride_h + 1;
  p.oW = (p.W + a.pad_l + a.pad_r - (a.dil_w * (p.kW - 1) + 1)) / a.stride_w + 1;
  if (os[0] != p.N || os[1] != 2 * p.kH * p.kW || os[2] != p.oH || os[3] != p.oW)
    return error("ai.m2occ DeformConv: offset must be [N, 2*kH*kW, oH, oW]");
  if (vm != nullptr) {
    std::vector<int64_t> ms;
    ORT_TRY(shape_of(vm, &ms));
    if (ms.size() != 4 || ms[0] != p.N || ms[1] != p.kH * p.kW || ms[2] != p.oH || ms[3] != p.oW)
      return error("ai.m2occ DeformConv: mask must be [N, kH*kW, oH, oW]");
  }
  p.K = p.kH * p.kW * p.C;
  const int64_t out_dims[4] = {p.N, p.M, p.oH, p.oW};
  float* y = nullptr;
  const float* x_nhwc = nullptr;
  ORT_TRY(output_and_channels_last(ctx, out_dims, 4, x, p.N, p.C, p.H * p.W, &y, &x_nhwc));
  if (x_nhwc == nullptr) return nullptr;
  const float* packed = packed_weights(k, w, p.M, p.C, p.kH * p.kW);
  p.a = &a; p.x_nhwc = x_nhwc; p.offset = off; p.mask = mask; p.bias = bias; p.w_packed = packed;
  p.y = y;
  // A tile's samples and accumulator together ~256 KB (half a Zen 3 / Skylake-SP core's L2).
  p.tile = std::max<int64_t>(kMr, 65536 / (p.C + p.M) / kMr * kMr);
  p.tiles_per_view = (p.oH * p.oW + p.tile - 1) / p.tile;
  return g_api->KernelContext_ParallelFor(ctx, run_tile, static_cast<size_t>(p.N * p.tiles_per_view), 0, &p);
}

bool all_equal(const std::vector<int64_t>& v, int64_t x) {
  return std::all_of(v.begin(), v.end(), [x](int64_t e) { return e == x; });
}

// A Conv's inputs: X, W, the optional B (null where absent), and the shapes of X and W.
OrtStatus* conv_inputs(OrtKernelContext* ctx, const float** x, const float** w, const float** bias,
                       std::vector<int64_t>* xs, std::vector<int64_t>* ws) {
  size_t n_in = 0;
  ORT_TRY(g_api->KernelContext_GetInputCount(ctx, &n_in));
  const OrtValue *vx, *vw, *vb = nullptr;
  *bias = nullptr;
  ORT_TRY(input_data(ctx, 0, &vx, x));
  ORT_TRY(input_data(ctx, 1, &vw, w));
  if (n_in > 2) ORT_TRY(input_data(ctx, 2, &vb, bias));
  ORT_TRY(shape_of(vx, xs));
  return shape_of(vw, ws);
}

OrtStatus* compute_conv3d(Kernel* k, OrtKernelContext* ctx) {
  if (k->a.group != 1 || !all_equal(k->strides, 1) || !all_equal(k->dilations, 1))
    return error("ai.m2occ Conv3d: only group 1, stride 1, dilation 1");
  const float *x, *w, *bias;
  std::vector<int64_t> xs, ws;
  ORT_TRY(conv_inputs(ctx, &x, &w, &bias, &xs, &ws));
  if (xs.size() != 5 || ws.size() != 5 || ws[1] != xs[1]) return error("ai.m2occ Conv3d: X [N, C, D, H, W], W [M, C, k, k, k]");
  Conv3dProblem p{};
  p.N = xs[0]; p.C = xs[1]; p.M = ws[0];
  if (p.M % kNr != 0) return error("ai.m2occ Conv3d: output channels must be a multiple of 16");
  p.S = 1; p.taps = 1;
  for (int d = 0; d < 3; ++d) {
    p.D[d] = xs[2 + d]; p.k[d] = ws[2 + d];
    const int64_t lo = k->pads.empty() ? 0 : k->pads[d], hi = k->pads.empty() ? 0 : k->pads[3 + d];
    // "same" size only: stride 1 and pads that sum to k - 1 on each axis, the decoder's 3x3x3 pad 1 among them
    if (lo + hi != p.k[d] - 1) return error("ai.m2occ Conv3d: pads must keep the size (k - 1 in all per axis)");
    p.pad[d] = lo;
    p.S *= p.D[d]; p.taps *= p.k[d];
  }
  p.K = p.taps * p.C;
  const int64_t out_dims[5] = {p.N, p.M, p.D[0], p.D[1], p.D[2]};
  float* y = nullptr;
  ORT_TRY(output_and_channels_last(ctx, out_dims, 5, x, p.N, p.C, p.S, &y, &p.x_last));
  if (p.x_last == nullptr) return nullptr;
  p.w_packed = packed_weights(k, w, p.M, p.C, p.taps);
  p.bias = bias;
  p.y = y;
  p.group = std::max<int64_t>(1, 256 / p.C);  // a GEMM block of >= 256 (taps x channels) where C is small
  p.tile = std::max<int64_t>(kMr, 65536 / (p.group * p.C + p.M) / kMr * kMr);
  p.tiles_per_view = (p.S + p.tile - 1) / p.tile;
  return g_api->KernelContext_ParallelFor(ctx, run_conv3d_tile, static_cast<size_t>(p.N * p.tiles_per_view), 0, &p);
}

// ---- Conv 3x3, stride 1, pad 1 as Winograd F(2x2, 3x3): the FPN's output convolutions (512 -> 512 channels) ----
//
// Each 2x2 block of outputs comes from a 4x4 input patch d: Y = A^T [(G g G^T) .* (B^T d B)] A, 16 products per
// block instead of 36, so the GEMM work is 16/36 of the direct convolution's (Lavin & Gray 2016). Per work item
// (kWt consecutive blocks in row-major block order) and per transform point xi: the blocks' transformed inputs V_xi
// [kWt][C] (channels-last, the same micro-kernel's A rows), times U_xi [C][M] (packed once), added with the signs of
// A^T .. A into the blocks' four outputs [kWt][4][M]; then the outputs are transposed into Y (NCHW).

constexpr int64_t kWt = 96;  // blocks per work item (16 micro-tiles): the weights (16 C M floats) are read once per item

// U[xi][j][c][l] = (G g G^T)[xi] of W[16 j + l][c] (g 3x3), computed in double.
void pack_winograd(const float* w, int64_t M, int64_t C, float* U) {
  const double G[4][3] = {{1, 0, 0}, {0.5, 0.5, 0.5}, {0.5, -0.5, 0.5}, {0, 0, 1}};
  for (int64_t m = 0; m < M; ++m)
    for (int64_t c = 0; c < C; ++c) {
      const float* g = w + (m * C + c) * 9;
      double t[4][3];
      for (int r = 0; r < 4; ++r)
        for (int q = 0; q < 3; ++q) t[r][q] = G[r][0] * g[q] + G[r][1] * g[3 + q] + G[r][2] * g[6 + q];
      for (int r = 0; r < 4; ++r)
        for (int q = 0; q < 4; ++q) {
          const double u = t[r][0] * G[q][0] + t[r][1] * G[q][1] + t[r][2] * G[q][2];
          U[(((r * 4 + q) * (M / kNr) + m / kNr) * C + c) * kNr + m % kNr] = static_cast<float>(u);
        }
    }
}

struct WinoProblem {
  int64_t N, C, H, W, M, TH, TW, items_per_view;  // TH x TW blocks of 2x2 outputs
  const float* x_last;  // [N, H, W, C]
  const float* U;       // [16][M/16][C][16]
  const float* bias;
  float* y;             // [N, M, H, W]
};

void run_winograd(void* user, size_t item) {
  const WinoProblem& p = *static_cast<const WinoProblem*>(user);
  const int64_t n = static_cast<int64_t>(item) / p.items_per_view;
  const int64_t q0 = (static_cast<int64_t>(item) % p.items_per_view) * kWt;  // first block, row-major
  const int64_t count = std::min<int64_t>(kWt, p.TH * p.TW - q0);
  const int64_t rows_used = (count + kMr - 1) / kMr * kMr;
  const int64_t C = p.C, M = p.M;
  thread_local std::vector<float> v_buf, m_buf, o_buf, d_buf;
  v_buf.assign(static_cast<size_t>(16 * kWt * C), 0.f);  // V[xi][block][c]
  m_buf.resize(static_cast<size_t>(kWt * M));             // one xi's products [block][M]
  o_buf.assign(static_cast<size_t>(4 * kWt * M), 0.f);    // outputs [a * 2 + b][block][M]
  d_buf.resize(static_cast<size_t>(16 * C));
  const float* img = p.x_last + n * p.H * p.W * C;
  float* d = d_buf.data();
  for (int64_t b = 0; b < count; ++b) {
    const int64_t y0 = 2 * ((q0 + b) / p.TW) - 1, x0 = 2 * ((q0 + b) % p.TW) - 1;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const int64_t yy = y0 + i, xx = x0 + j;
        float* dst = d + (i * 4 + j) * C;
        if (yy < 0 || yy >= p.H || xx < 0 || xx >= p.W) std::memset(dst, 0, sizeof(float) * C);
        else std::memcpy(dst, img + (yy * p.W + xx) * C, sizeof(float) * C);
      }
    // V = B^T d B, 8 channels at a time; B^T rows: (1,0,-1,0) (0,1,1,0) (0,-1,1,0) (0,1,0,-1)
    for (int64_t c = 0; c < C; c += 8) {
      __m256 t[4][4];
      for (int j = 0; j < 4; ++j) {
        const __m256 d0 = _mm256_loadu_ps(d + (0 * 4 + j) * C + c), d1 = _mm256_loadu_ps(d + (1 * 4 + j) * C + c);
        const __m256 d2 = _mm256_loadu_ps(d + (2 * 4 + j) * C + c), d3 = _mm256_loadu_ps(d + (3 * 4 + j) * C + c);
        t[0][j] = _mm256_sub_ps(d0, d2); t[1][j] = _mm256_add_ps(d1, d2);
        t[2][j] = _mm256_sub_ps(d2, d1); t[3][j] = _mm256_sub_ps(d1, d3);
      }
      for (int r = 0; r < 4; ++r) {
        const __m256 v[4] = {_mm256_sub_ps(t[r][0], t[r][2]), _mm256_add_ps(t[r][1], t[r][2]),
                             _mm256_sub_ps(t[r][2], t[r][1]), _mm256_sub_ps(t[r][1], t[r][3])};
        for (int q = 0; q < 4; ++q) _mm256_storeu_ps(v_buf.data() + ((r * 4 + q) * kWt + b) * C + c, v[q]);
      }
    }
  }
  // Y[a][b'] gets M[r][q] with sign AT[a][r] * AT[b'][q]; AT = (1,1,1,0), (0,1,-1,-1)
  const float AT[2][4] = {{1, 1, 1, 0}, {0, 1, -1, -1}};
  for (int xi = 0; xi < 16; ++xi) {
    std::fill(m_buf.begin(), m_buf.end(), 0.f);
    tile_gemm(v_buf.data() + xi * kWt * C, rows_used, C, p.U + xi * M * C, C, 0, M, m_buf.data());
    const int r = xi / 4, q = xi % 4;
    for (int o = 0; o < 4; ++o) {
      const float sgn = AT[o / 2][r] * AT[o % 2][q];
      if (sgn == 0.f) continue;
      const __m256 s8 = _mm256_set1_ps(sgn);
      float* out = o_buf.data() + o * kWt * M;
      for (int64_t i = 0; i < count * M; i += 8)
        _mm256_storeu_ps(out + i, _mm256_fmadd_ps(s8, _mm256_loadu_ps(m_buf.data() + i), _mm256_loadu_ps(out + i)));
    }
  }
  // out[a * 2 + b'][block][m] -> Y[m][2 ty + a][2 tx + b'], per run of blocks in one block row and per output row:
  // [2 blocks][M] channels-last, transposed into Y
  thread_local std::vector<float> row_buf;
  row_buf.resize(static_cast<size_t>(2 * kWt * M));
  float* Y = p.y + n * M * p.H * p.W;
  for (int64_t b0 = 0; b0 < count;) {
    const int64_t ty = (q0 + b0) / p.TW, tx0 = (q0 + b0) % p.TW;
    const int64_t run = std::min(count - b0, p.TW - tx0);
    for (int a = 0; a < 2; ++a) {
      const int64_t yy = 2 * ty + a;
      if (yy >= p.H) break;
      for (int64_t b = 0; b < run; ++b)
        for (int bb = 0; bb < 2; ++bb)
          std::memcpy(row_buf.data() + (2 * b + bb) * M, o_buf.data() + ((a * 2 + bb) * kWt + b0 + b) * M,
                      sizeof(float) * M);
      const int64_t cols = std::min<int64_t>(2 * run, p.W - 2 * tx0);
      write_tile(row_buf.data(), cols, M, p.bias, Y + yy * p.W + 2 * tx0, p.H * p.W);
    }
    b0 += run;
  }
}

OrtStatus* compute_winograd(Kernel* k, OrtKernelContext* ctx) {
  if (k->a.group != 1 || !all_equal(k->strides, 1) || !all_equal(k->dilations, 1) || k->pads.size() != 4 ||
      !all_equal(k->pads, 1))
    return error("ai.m2occ Conv2dWinograd: only 3x3, group 1, stride 1, dilation 1, pads 1");
  const float *x, *w, *bias;
  std::vector<int64_t> xs, ws;
  ORT_TRY(conv_inputs(ctx, &x, &w, &bias, &xs, &ws));
  if (xs.size() != 4 || ws.size() != 4 || ws[1] != xs[1] || ws[2] != 3 || ws[3] != 3)
    return error("ai.m2occ Conv2dWinograd: X [N, C, H, W], W [M, C, 3, 3]");
  WinoProblem p{};
  p.N = xs[0]; p.C = xs[1]; p.H = xs[2]; p.W = xs[3]; p.M = ws[0];
  if (p.M % kNr != 0 || p.C % 8 != 0) return error("ai.m2occ Conv2dWinograd: channels must be multiples of 16 (out), 8 (in)");
  const int64_t out_dims[4] = {p.N, p.M, p.H, p.W};
  float* y = nullptr;
  ORT_TRY(output_and_channels_last(ctx, out_dims, 4, x, p.N, p.C, p.H * p.W, &y, &p.x_last));
  if (p.x_last == nullptr) return nullptr;
  const float* U = k->wino;
  if (U == nullptr || k->wino_m != p.M || k->wino_c != p.C) {
    thread_local std::vector<float> scratch;
    float* aligned = aligned_in(&scratch, static_cast<size_t>(16 * p.M * p.C));
    pack_winograd(w, p.M, p.C, aligned);
    U = aligned;
  }
  p.U = U; p.bias = bias; p.y = y;
  p.TH = (p.H + 1) / 2; p.TW = (p.W + 1) / 2;
  p.items_per_view = (p.TH * p.TW + kWt - 1) / kWt;
  return g_api->KernelContext_ParallelFor(ctx, run_winograd, static_cast<size_t>(p.N * p.items_per_view), 0, &p);
}

// ---- the OrtCustomOp plumbing ----

OrtStatus* attr_ints(const OrtKernelInfo* info, const char* name, std::vector<int64_t>* out) {
  size_t n = 0;
  OrtStatus* s = g_api->KernelInfoGetAttributeArray_int64(info, name, nullptr, &n);
  if (s != nullptr) { g_api->ReleaseStatus(s); out->clear(); return nullptr; }  // absent: the default
  out->assign(n, 0);
  return g_api->KernelInfoGetAttributeArray_int64(info, name, out->data(), &n);
}

int64_t attr_int(const OrtKernelInfo* info, const char* name, int64_t fallback) {
  int64_t v = fallback;
  OrtStatus* s = g_api->KernelInfoGetAttribute_int64(info, name, &v);
  if (s != nullptr) { g_api->ReleaseStatus(s); return fallback; }
  return v;
}

OrtStatus* ORT_API_CALL create_kernel(const OrtCustomOp* op, const OrtApi*, const OrtKernelInfo* info, void** out) {
  auto* k = new Kernel();
  OrtStatus* s = attr_ints(info, "strides", &k->strides);
  if (s == nullptr) s = attr_ints(info, "pads", &k->pads);
  if (s == nullptr) s = attr_ints(info, "dilations", &k->dilations);
  if (s != nullptr) { delete k; return s; }
  if (k->strides.size() == 2) { k->a.stride_h = k->strides[0]; k->a.stride_w = k->strides[1]; }
  if (k->pads.size() == 4) { k->a.pad_t = k->pads[0]; k->a.pad_l = k->pads[1]; k->a.pad_b = k->pads[2]; k->a.pad_r = k->pads[3]; }
  if (k->dilations.size() == 2) { k->a.dil_h = k->dilations[0]; k->a.dil_w = k->dilations[1]; }
  k->a.group = attr_int(info, "group", 1);
  k->a.offset_group = attr_int(info, "offset_group", 1);
  int is_const = 0;
  const OrtValue* wv = nullptr;
  s = g_api->KernelInfoGetConstantInput_tensor(info, 1, &is_const, &wv);
  if (s != nullptr) { g_api->ReleaseStatus(s); is_const = 0; }
  std::vector<int64_t> ws;
  void* wp = nullptr;
  if (is_const && wv != nullptr && shape_of(wv, &ws) == nullptr && ws.size() >= 3 && ws[0] % kNr == 0 &&
      g_api->GetTensorMutableData(const_cast<OrtValue*>(wv), &wp) == nullptr) {
    const float* w = static_cast<const float*>(wp);
    int64_t taps = 1;
    for (size_t d = 2; d < ws.size(); ++d) taps *= ws[d];
    if (std::strcmp(op->GetName(op), "Conv2dWinograd") == 0) {
      if (ws.size() == 4 && taps == 9) {
        k->wino_m = ws[0];
        k->wino_c = ws[1];
        k->wino = aligned_in(&k->packed_storage, static_cast<size_t>(16 * ws[0] * ws[1]));
        pack_winograd(w, ws[0], ws[1], k->wino);
      }
    } else {
      k->packed_m = ws[0];
      k->packed_k = ws[1] * taps;
      k->packed = aligned_in(&k->packed_storage, static_cast<size_t>(k->packed_m * k->packed_k));
      pack_weights(w, ws[0], ws[1], taps, k->packed);
    }
  }
  *out = k;
  return nullptr;
}

OrtStatus* ORT_API_CALL kernel_compute(void* kernel, OrtKernelContext* ctx) {
  return compute(static_cast<Kernel*>(kernel), ctx);
}
OrtStatus* ORT_API_CALL conv3d_compute(void* kernel, OrtKernelContext* ctx) {
  return compute_conv3d(static_cast<Kernel*>(kernel), ctx);
}
OrtStatus* ORT_API_CALL winograd_compute(void* kernel, OrtKernelContext* ctx) {
  return compute_winograd(static_cast<Kernel*>(kernel), ctx);
}
void ORT_API_CALL kernel_destroy(void* kernel) { delete static_cast<Kernel*>(kernel); }
const char* ORT_API_CALL op_name(const OrtCustomOp*) { return "DeformConv"; }
const char* ORT_API_CALL conv3d_name(const OrtCustomOp*) { return "Conv3d"; }
const char* ORT_API_CALL winograd_name(const OrtCustomOp*) { return "Conv2dWinograd"; }
const char* ORT_API_CALL op_ep(const OrtCustomOp*) { return "CPUExecutionProvider"; }
ONNXTensorElementDataType ORT_API_CALL io_type(const OrtCustomOp*, size_t) {
  return ONNX_TENSOR_ELEMENT_DATA_TYPE_FLOAT;
}
size_t ORT_API_CALL input_count(const OrtCustomOp*) { return 5; }
size_t ORT_API_CALL conv3d_input_count(const OrtCustomOp*) { return 3; }
size_t ORT_API_CALL output_count(const OrtCustomOp*) { return 1; }
OrtCustomOpInputOutputCharacteristic ORT_API_CALL input_kind(const OrtCustomOp*, size_t i) {
  return i < 3 ? INPUT_OUTPUT_REQUIRED : INPUT_OUTPUT_OPTIONAL;
}
OrtCustomOpInputOutputCharacteristic ORT_API_CALL conv3d_input_kind(const OrtCustomOp*, size_t i) {
  return i < 2 ? INPUT_OUTPUT_REQUIRED : INPUT_OUTPUT_OPTIONAL;
}
OrtCustomOpInputOutputCharacteristic ORT_API_CALL output_kind(const OrtCustomOp*, size_t) {
  return INPUT_OUTPUT_REQUIRED;
}
OrtMemType ORT_API_CALL input_mem(const OrtCustomOp*, size_t) { return OrtMemTypeDefault; }
int ORT_API_CALL zero(const OrtCustomOp*) { return 0; }
int ORT_API_CALL one(const OrtCustomOp*) { return 1; }
int ORT_API_CALL max_version(const OrtCustomOp*) { return 1 << 30; }

OrtCustomOp make_op() {
  OrtCustomOp op;
  std::memset(&op, 0, sizeof(op));
  op.version = 17;  // the struct's fields up to KernelComputeV2 / GetStartVersion are what this library fills
  op.GetName = op_name;
  op.GetExecutionProviderType = op_ep;
  op.GetInputType = io_type;
  op.GetInputTypeCount = input_count;
  op.GetOutputType = io_type;
  op.GetOutputTypeCount = output_count;
  op.GetInputCharacteristic = input_kind;
  op.GetOutputCharacteristic = output_kind;
  op.GetInputMemoryType = input_mem;
  op.GetVariadicInputMinArity = one;
  op.GetVariadicInputHomogeneity = zero;
  op.GetVariadicOutputMinArity = one;
  op.GetVariadicOutputHomogeneity = zero;
  op.CreateKernelV2 = create_kernel;
  op.KernelComputeV2 = kernel_compute;
  op.KernelDestroy = kernel_destroy;
  op.GetStartVersion = one;
  op.GetEndVersion = max_version;
  return op;
}

OrtCustomOp make_conv3d_op() {
  OrtCustomOp op = make_op();
  op.GetName = conv3d_name;
  op.GetInputTypeCount = conv3d_input_count;
  op.GetInputCharacteristic = conv3d_input_kind;
  op.KernelComputeV2 = conv3d_compute;
  return op;
}

OrtCustomOp make_winograd_op() {
  OrtCustomOp op = make_conv3d_op();
  op.GetName = winograd_name;
  op.KernelComputeV2 = winograd_compute;
  return op;
}

OrtCustomOp g_deform_conv = make_op();
OrtCustomOp g_winograd = make_winograd_op();
OrtCustomOp g_conv3d = make_conv3d_op();

}  // namespace

extern "C" {

// The library's entry point (OrtApi::RegisterCustomOpsLibrary_V2 / SessionOptions.register_custom_ops_library).
__attribute__((visibility("default"))) OrtStatus* ORT_API_CALL RegisterCustomOps(OrtSessionOptions* options,
                                                                                  const OrtApiBase* base) {
  g_api = base->GetApi(17);
  if (g_api == nullptr) return nullptr;  // ONNX Runtime older than 1.17: nothing registered, the graph fails to load
  OrtCustomOpDomain* domain = nullptr;
  ORT_TRY(g_api->CreateCustomOpDomain("ai.m2occ", &domain));
  ORT_TRY(g_api->CustomOpDomain_Add(domain, &g_deform_conv));
  ORT_TRY(g_api->CustomOpDomain_Add(domain, &g_conv3d));
  ORT_TRY(g_api->CustomOpDomain_Add(domain, &g_winograd));
  return g_api->AddCustomOpDomain(options, domain);
}

}  // extern "C"
