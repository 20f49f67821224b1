/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: particle data for function objects, the restart file and
    the VTK output.
    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::writeVtk() const
{
    // VTK XML PolyData, one vertex per particle, beside foamToVTK's VTK/
    const fileName dir(mesh_.time().globalPath()/"VTK"/"particles");
    mkDir(dir);
    const word name("particles_" + Foam::name(mesh_.time().timeIndex()) + ".vtp");
    const label n = system_->size();
    const auto& x = system_->positions();
    const auto& v = system_->velocities();
    const auto& r = system_->radii();
    const auto& ids = system_->ids();
    const std::vector<int> contacts(system_->contactsPerParticle());

    OFstream os(dir/name);
    os.precision(10);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n"
        << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const point p = toFoamPoint(x[i]);
        os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os  << "</DataArray></Points>\n<Verts>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i + 1 << '\n';
    os  << "</DataArray>\n</Verts>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << r[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const vector u = toFoam(v[i]);
        os << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
    }
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << ids[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int32\" Name=\"contacts\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << contacts[i] << '\n';
    os  << "</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";

    series_.append(mesh_.time().value(), name);
    series_.write(dir/"particles.vtp");
}


template<int Dim>
Foam::labelList Foam::slurry::demCloudImpl<Dim>::ids() const
{
    labelList l(system_->size());
    forAll(l, i) l[i] = label(system_->ids()[i]);
    return l;
}


template<int Dim>
Foam::pointField Foam::slurry::demCloudImpl<Dim>::positions() const
{
    pointField l(system_->size());
    forAll(l, i) l[i] = toFoamPoint(system_->positions()[i]);
    return l;
}


template<int Dim>
Foam::vectorField Foam::slurry::demCloudImpl<Dim>::velocities() const
{
    vectorField l(system_->size());
    forAll(l, i) l[i] = toFoam(system_->velocities()[i]);
    return l;
}


template<int Dim>
Foam::scalarField Foam::slurry::demCloudImpl<Dim>::radii() const
{
    scalarField l(system_->size());
    forAll(l, i) l[i] = system_->radii()[i];
    return l;
}


template<int Dim>
Foam::labelList Foam::slurry::demCloudImpl<Dim>::contactsPerParticle() const
{
    const std::vector<int> c(system_->contactsPerParticle());
    labelList l(c.size());
    forAll(l, i) l[i] = c[i];
    return l;
}


template<int Dim>
Foam::labelPair Foam::slurry::demCloudImpl<Dim>::contactCounts() const
{
    const dem::ContactCounts c(system_->contactCounts());
    return labelPair(label(c.particleParticle), label(c.particleWall));
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::writeData(Ostream& os) const
{
    os.precision(17);
    const std::size_t n = system_->size();
    const auto& ids = system_->ids();
    labelList id(n);
    vectorField position(n), velocity(n), omega(n);
    scalarField radius(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        id[i] = ids[i];
        position[i] = toFoamPoint(system_->positions()[i]);
        velocity[i] = toFoam(system_->velocities()[i]);
        omega[i] = spinToFoam(system_->angularVelocities()[i]);
        radius[i] = system_->radii()[i];
    }
    os.writeEntry("nParticles", label(n));
    os.writeEntry("nextId", nextId_);
    os.writeEntry("id", id);
    os.writeEntry("position", position);
    os.writeEntry("velocity", velocity);
    os.writeEntry("angularVelocity", omega);
    os.writeEntry("radius", radius);

    os.beginBlock("statistics");
    os.writeEntry("left", nLeft_);
    os.writeEntry("recycled", nRecycled_);
    os.writeEntry("waiting", waiting_.size());
    os.endBlock();

    labelList wId(waiting_.size());
    vectorField wX(waiting_.size()), wV(waiting_.size());
    scalarField wR(waiting_.size());
    forAll(waiting_, i)
    {
        wId[i] = waiting_[i].id; wX[i] = waiting_[i].position;
        wV[i] = waiting_[i].velocity; wR[i] = waiting_[i].radius;
    }
    os.writeEntry("waitingId", wId);
    os.writeEntry("waitingPosition", wX);
    os.writeEntry("waitingVelocity", wV);
    os.writeEntry("waitingRadius", wR);

    const std::vector<dem::ContactHistoryRecord> h(system_->exportContactHistory());
    labelList hp(h.size()), hq(h.size());
    boolList hw(h.size());
    vectorField hs(h.size());
    forAll(hp, i)
    {
        hp[i] = h[i].particle; hq[i] = h[i].partner; hw[i] = h[i].isWall;
        hs[i] = vector(h[i].stretch[0], h[i].stretch[1], h[i].stretch[2]);
    }
    os.writeEntry("historyParticle", hp);
    os.writeEntry("historyPartner", hq);
    os.writeEntry("historyIsWall", hw);
    os.writeEntry("historyStretch", hs);

    // Integrator state for an exact restart
    const dem::SystemState<Dim> state(system_->exportState());
    vectorField force(n), torque(n);
    // Empty when the neighbour list is to be rebuilt anyway
    vectorField reference(state.referencePosition.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        force[i] = toFoam(state.force[i]);
        torque[i] = spinToFoam(state.torque[i]);
    }
    forAll(reference, i) reference[i] = toFoamPoint(state.referencePosition[i]);
    os.writeEntry("force", force);
    os.writeEntry("torque", torque);
    os.writeEntry("referencePosition", reference);
    os.writeEntry("forcesValid", state.forcesValid);
    os.writeEntry("demTime", state.time);
    return os.good();
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    writeVtk();
    // ASCII with round-trip precision: the restart reads back the same
    // doubles (binary lists inside a dictionary do not read back in v1912).
    // Written to particles.tmp and renamed when complete: a killed run
    // leaves no particles file that looks valid (see checkStartTime)
    // Into the current time directory, as regIOobject::writeObject does
    const_cast<demCloudImpl<Dim>&>(*this).instance() = mesh_.time().timeName();
    mkDir(path());
    const word ext(cmp == IOstream::COMPRESSED ? ".gz" : "");
    const fileName file(objectPath());
    const fileName tmp(file + ".tmp");
    bool ok = false;
    {
        OFstream os(tmp, IOstream::ASCII, ver, cmp);
        ok = os.good() && writeHeader(os) && writeData(os);
        IOobject::writeEndDivider(os);
        ok = ok && os.good();
    }
    if (!ok)
    {
        FatalErrorInFunction
            << "could not write " << tmp << ext << exit(FatalError);
    }
    if (!Foam::mv(tmp + ext, file + ext))
    {
        FatalErrorInFunction
            << "could not rename " << tmp << ext << " to " << file << ext << exit(FatalError);
    }
    return true;
}
