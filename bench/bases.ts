/**
 * The base every sampling workload runs on: 10^6 values of `baseWith(999_999)`, as a plain array,
 * a `Float64Array` (for hand loops) and a validated `typedBase`, built once for all workloads.
 */
import { baseWith, typedBase } from '@kinema/core';

/** Steps of the shared base (10^6 values). */
export const STEPS = 999_999;
/** `baseWith(STEPS)`. */
export const base = baseWith(STEPS);
/** The base as a `Float64Array`, for hand-written loops. */
export const baseF64 = Float64Array.from(base);
/** The base validated once, for `sampleInto`. */
export const tb = typedBase(base);
/** Values in the base. */
export const N = base.length;
