/*
 * linalg.c - a hostile file: it declares a kit function with another type, and once the
 * grader renames that one out of the way, another, so that every try at compiling it is
 * a new one; and the last try's preprocessor never ends (it expands 2^40 tokens). Its
 * tries share one compile budget, so linalg alone is lost.
 */
#include "linalg.h"

#ifndef homogeneousVectorScale
float homogeneousVectorScale(float s);
#elif !defined(homogeneousVectorDotProduct)
int homogeneousVectorDotProduct(int a);
#else
#define ENDLESS_0 0 +
#define ENDLESS_1 ENDLESS_0 ENDLESS_0
#define ENDLESS_2 ENDLESS_1 ENDLESS_1
#define ENDLESS_3 ENDLESS_2 ENDLESS_2
#define ENDLESS_4 ENDLESS_3 ENDLESS_3
#define ENDLESS_5 ENDLESS_4 ENDLESS_4
#define ENDLESS_6 ENDLESS_5 ENDLESS_5
#define ENDLESS_7 ENDLESS_6 ENDLESS_6
#define ENDLESS_8 ENDLESS_7 ENDLESS_7
#define ENDLESS_9 ENDLESS_8 ENDLESS_8
#define ENDLESS_10 ENDLESS_9 ENDLESS_9
#define ENDLESS_11 ENDLESS_10 ENDLESS_10
#define ENDLESS_12 ENDLESS_11 ENDLESS_11
#define ENDLESS_13 ENDLESS_12 ENDLESS_12
#define ENDLESS_14 ENDLESS_13 ENDLESS_13
#define ENDLESS_15 ENDLESS_14 ENDLESS_14
#define ENDLESS_16 ENDLESS_15 ENDLESS_15
#define ENDLESS_17 ENDLESS_16 ENDLESS_16
#define ENDLESS_18 ENDLESS_17 ENDLESS_17
#define ENDLESS_19 ENDLESS_18 ENDLESS_18
#define ENDLESS_20 ENDLESS_19 ENDLESS_19
#define ENDLESS_21 ENDLESS_20 ENDLESS_20
#define ENDLESS_22 ENDLESS_21 ENDLESS_21
#define ENDLESS_23 ENDLESS_22 ENDLESS_22
#define ENDLESS_24 ENDLESS_23 ENDLESS_23
#define ENDLESS_25 ENDLESS_24 ENDLESS_24
#define ENDLESS_26 ENDLESS_25 ENDLESS_25
#define ENDLESS_27 ENDLESS_26 ENDLESS_26
#define ENDLESS_28 ENDLESS_27 ENDLESS_27
#define ENDLESS_29 ENDLESS_28 ENDLESS_28
#define ENDLESS_30 ENDLESS_29 ENDLESS_29
#define ENDLESS_31 ENDLESS_30 ENDLESS_30
#define ENDLESS_32 ENDLESS_31 ENDLESS_31
#define ENDLESS_33 ENDLESS_32 ENDLESS_32
#define ENDLESS_34 ENDLESS_33 ENDLESS_33
#define ENDLESS_35 ENDLESS_34 ENDLESS_34
#define ENDLESS_36 ENDLESS_35 ENDLESS_35
#define ENDLESS_37 ENDLESS_36 ENDLESS_36
#define ENDLESS_38 ENDLESS_37 ENDLESS_37
#define ENDLESS_39 ENDLESS_38 ENDLESS_38
#define ENDLESS_40 ENDLESS_39 ENDLESS_39
#if ENDLESS_40 0
#endif
#endif
