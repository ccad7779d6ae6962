/* An indirect function: its resolver would run while the library loads. */
static Vector3f (*pickSubtract(void))(Vector3f, Vector3f)
{
    return homogeneousVectorSubtract;
}

Vector3f fastSubtract(Vector3f v1, Vector3f v2) __attribute__((ifunc("pickSubtract")));
/* A pointer to it, so that the loader would resolve it (and run pickSubtract) at load. */
Vector3f (*keepFastSubtract)(Vector3f, Vector3f) = fastSubtract;
