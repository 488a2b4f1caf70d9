// The grid kernel of nurbs_batch_kernels.inc (included there, inside its namespace: the same internal
// linkage per instruction set): one tile of at most kChunk grid columns and kChunk grid rows.
//
// The u pass of the tensor product, T_d[r] = sum_k N^(d)_k(u_i) P[r][span_i - p + k], depends on the column and
// the control row only; it is computed once per tile and reused for every grid row. The v pass then runs across
// the tile's columns with the row's basis values as scalars, so it vectorises without gathers.
//
// Origins (shared::homogeneousDerivatives sums a span block relative to its first point B): the u pass sums row
// r relative to its own first point R of the column's block, and stores R. The v pass moves a row to B once per
// v span: w (P - B) = w (P - R) + (R - B) w, so T' = T + (R - B) T.w, where R - B is a difference of two
// control points, as exact as the block's own.

// T per tile row: [d * 4 + component][column], d the u derivative order, then R [12 + component][column].
constexpr std::size_t kRowStride = 15 * kChunk;
// A block row moved to B: [d * 4 + component][column].
constexpr std::size_t kBlockStride = 12 * kChunk;

template <bool kRational>
void tileUPass(const NurbsSurface& s, const Chunk& c, int nx, int rowLo, int rowHi, double* tSlot) {
  const int p = s.degreeU(), nu = s.countU();
  const glm::dvec4* cw = s.homogeneousControlPoints().data();
  for (int r = rowLo; r <= rowHi; ++r) {
    double* t = tSlot + static_cast<std::size_t>(r - rowLo) * kRowStride;
    for (int i = 0; i < nx; ++i) {
      const std::size_t firstPoint = static_cast<std::size_t>(r) * nu + (c.spanU[i] - p);
      const glm::dvec4* row = cw + firstPoint;
      const glm::dvec3 origin = s.points()[firstPoint];  // Cartesian, as in tensorChunkOf
      for (int m = 0; m < 3; ++m) t[(12 + m) * kChunk + i] = origin[m];
      Quad t0 = {}, t1 = {}, t2 = {};
      for (int k = 0; k <= p; ++k) {
        const Quad cp = load(relativeTo<kRational>(row[k], origin));
        t0 += c.bu[0][k][i] * cp;
        t1 += c.bu[1][k][i] * cp;
        t2 += c.bu[2][k][i] * cp;
      }
      for (int m = 0; m < 4; ++m) {
        t[(0 + m) * kChunk + i] = lane(t0, m);
        t[(4 + m) * kChunk + i] = lane(t1, m);
        t[(8 + m) * kChunk + i] = lane(t2, m);
      }
    }
  }
}

// The q + 1 rows of v span `span`'s block moved to its origin B (into blockSlot), and B into c.origin.
template <bool kRational>
void moveBlockRows(Chunk& c, int nx, int q, int rowLo, int span, const double* tSlot, double* blockSlot) {
  const double* firstRow = tSlot + static_cast<std::size_t>(span - q - rowLo) * kRowStride;
  for (int m = 0; m < 3; ++m) std::copy_n(firstRow + (12 + m) * kChunk, nx, c.origin[m]);
  for (int l = 0; l <= q; ++l) {
    const double* t = tSlot + static_cast<std::size_t>(span - q + l - rowLo) * kRowStride;
    double* moved = blockSlot + static_cast<std::size_t>(l) * kBlockStride;
    std::copy_n(t, kBlockStride, moved);
    if (l == 0) continue;  // R - B = 0
    for (int m = 0; m < 3; ++m) {
      const double *rowOrigin = t + (12 + m) * kChunk, *blockOrigin = c.origin[m];
      double *x0 = moved + m * kChunk, *x1 = moved + (4 + m) * kChunk, *x2 = moved + (8 + m) * kChunk;
      if (kRational) {
        const double *w0 = t + 3 * kChunk, *w1 = t + 7 * kChunk, *w2 = t + 11 * kChunk;
        for (int i = 0; i < nx; ++i) {
          const double d = rowOrigin[i] - blockOrigin[i];
          x0[i] += d * w0[i];
          x1[i] += d * w1[i];
          x2[i] += d * w2[i];
        }
      } else {  // weights 1: the basis sums T0.w, T1.w, T2.w are 1, 0, 0 up to their round-off
        for (int i = 0; i < nx; ++i) x0[i] += rowOrigin[i] - blockOrigin[i];
      }
    }
  }
}

// The v pass of grid row j over the moved block rows, into c.h.
void tileVPass(Chunk& c, int nx, int q, int j, const double* blockSlot) {
  for (int l = 0; l <= q; ++l) {
    const double* t = blockSlot + static_cast<std::size_t>(l) * kBlockStride;
    const double n0 = c.bv[0][l][j], n1 = c.bv[1][l][j], n2 = c.bv[2][l][j];
    // The reference accumulates from 0.0; 0.0 + x (x + 0.0 here) turns -0 into +0 and is x otherwise,
    // so the first term needs no zeroed accumulator.
    for (int m = 0; m < 4; ++m) {
      const double *t0 = t + m * kChunk, *t1 = t + (4 + m) * kChunk, *t2 = t + (8 + m) * kChunk;
      double *h00 = c.h[kA00 + m], *h01 = c.h[kA01 + m], *h02 = c.h[kA02 + m], *h10 = c.h[kA10 + m],
             *h11 = c.h[kA11 + m], *h20 = c.h[kA20 + m];
      if (l == 0)
        for (int i = 0; i < nx; ++i) {
          h00[i] = n0 * t0[i] + 0.0;
          h01[i] = n1 * t0[i] + 0.0;
          h02[i] = n2 * t0[i] + 0.0;
          h10[i] = n0 * t1[i] + 0.0;
          h11[i] = n1 * t1[i] + 0.0;
          h20[i] = n0 * t2[i] + 0.0;
        }
      else
        for (int i = 0; i < nx; ++i) {
          h00[i] += n0 * t0[i];
          h01[i] += n1 * t0[i];
          h02[i] += n2 * t0[i];
          h10[i] += n0 * t1[i];
          h11[i] += n1 * t1[i];
          h20[i] += n0 * t2[i];
        }
    }
  }
}

// Tile columns [i0, i1) and rows [j0, j1).
template <bool kRational>
void tileOf(const NurbsSurface& s, const SpanTable& spansU, const SpanTable& spansV, std::span<const double> us,
            std::span<const double> vs, std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1,
            AttributeBatch& out, std::size_t first, bool stream) {
  Chunk& c = chunkScratch();
  thread_local std::vector<double> tSlot, blockSlot;  // grown to the largest tile seen
  const int p = s.degreeU(), q = s.degreeV();
  const int nx = static_cast<int>(i1 - i0), ny = static_cast<int>(j1 - j0);
  std::copy_n(us.data() + i0, nx, c.u);
  std::copy_n(vs.data() + j0, ny, c.v);
  const int paddedX = prepareDirection(spansU, c.u, nx, c.spanU);
  const int paddedY = prepareDirection(spansV, c.v, ny, c.spanV);
  int rowLo = s.countV(), rowHi = 0;
  for (int j = 0; j < ny; ++j) {
    rowLo = std::min(rowLo, c.spanV[j] - q);
    rowHi = std::max(rowHi, c.spanV[j]);
  }
  basisOf(p, s.knotsU().data(), c.spanU, c.u, paddedX, c.window, c.bu);
  basisOf(q, s.knotsV().data(), c.spanV, c.v, paddedY, c.window, c.bv);
  tSlot.resize(static_cast<std::size_t>(rowHi - rowLo + 1) * kRowStride);
  tileUPass<kRational>(s, c, nx, rowLo, rowHi, tSlot.data());
  blockSlot.resize(static_cast<std::size_t>(q + 1) * kBlockStride);
  int movedSpan = -1;  // consecutive grid rows share their v span
  for (int j = 0; j < ny; ++j) {
    if (c.spanV[j] != movedSpan) {
      movedSpan = c.spanV[j];
      moveBlockRows<kRational>(c, nx, q, rowLo, movedSpan, tSlot.data(), blockSlot.data());
    }
    tileVPass(c, nx, q, j, blockSlot.data());
    finishInto(c, nx, out, first + (j0 + j) * us.size() + i0, stream);
  }
  endStreaming(stream);
}

void tile(const NurbsSurface& s, const SpanTable& spansU, const SpanTable& spansV, std::span<const double> us,
          std::span<const double> vs, std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1,
          AttributeBatch& out, std::size_t first, bool stream) {
  auto run = s.isRational() ? &tileOf<true> : &tileOf<false>;
  run(s, spansU, spansV, us, vs, i0, i1, j0, j1, out, first, stream);
}
