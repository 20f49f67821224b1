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
    // (parallel: all processors' particles gathered, one file and one
    // series written by the master)
    gathered g;
    if (exchange_)
    {
        gatherParticles(g, false);
        if (!Pstream::master()) return;
    }
    else
    {
        const label n = system_->size();
        const std::vector<int> c(system_->contactsPerParticle());
        g.id.setSize(n); g.position.setSize(n); g.velocity.setSize(n);
        g.radius.setSize(n); g.contacts.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            g.id[i] = label(system_->ids()[i]);
            g.position[i] = toFoamPoint(system_->positions()[i]);
            g.velocity[i] = toFoam(system_->velocities()[i]);
            g.radius[i] = system_->radii()[i];
            g.contacts[i] = c[i];
        }
    }
    const fileName dir(mesh_.time().globalPath()/"VTK"/"particles");
    mkDir(dir);
    const word name("particles_" + Foam::name(mesh_.time().timeIndex()) + ".vtp");
    const label n = g.id.size();
    const labelList& ids = g.id;
    const labelList& contacts = g.contacts;

    OFstream os(dir/name);
    os.precision(10);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n"
        << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const point& p = g.position[i];
        os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os  << "</DataArray></Points>\n<Verts>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i + 1 << '\n';
    os  << "</DataArray>\n</Verts>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << g.radius[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const vector& u = g.velocity[i];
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
Foam::labelList Foam::slurry::demCloudImpl<Dim>::cells() const
{
    labelList l(system_->size());
    forAll(l, i) l[i] = cellOfId_[system_->ids()[i]];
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
void Foam::slurry::demCloudImpl<Dim>::localParticles(gathered& g) const
{
    // This System's particles in the DEM's order, with the integrator's
    // state (reference positions: a restart rebuilds the same list)
    const std::size_t n = system_->size();
    const dem::SystemState<Dim> state(system_->exportState());
    g.id.setSize(n); g.position.setSize(n); g.velocity.setSize(n); g.omega.setSize(n);
    g.radius.setSize(n); g.force.setSize(n); g.torque.setSize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        g.id[i] = label(system_->ids()[i]);
        g.position[i] = toFoamPoint(system_->positions()[i]);
        g.velocity[i] = toFoam(system_->velocities()[i]);
        g.omega[i] = spinToFoam(system_->angularVelocities()[i]);
        g.radius[i] = system_->radii()[i];
        g.force[i] = toFoam(state.force[i]);
        g.torque[i] = spinToFoam(state.torque[i]);
    }
    const std::vector<dem::ContactHistoryRecord>& h = state.contacts;
    g.hp.setSize(h.size()); g.hq.setSize(h.size()); g.hw.setSize(h.size()); g.hs.setSize(h.size());
    forAll(g.hp, i)
    {
        g.hp[i] = h[i].particle; g.hq[i] = h[i].partner; g.hw[i] = h[i].isWall;
        g.hs[i] = vector(h[i].stretch[0], h[i].stretch[1], h[i].stretch[2]);
    }
    // Empty when the neighbour list is to be rebuilt anyway
    g.reference.setSize(state.referencePosition.size());
    forAll(g.reference, i) g.reference[i] = toFoamPoint(state.referencePosition[i]);
    g.forcesValid = state.forcesValid;
    g.demTime = writtenDemTime();
    g.left = nLeft_;
    g.recycled = boundary_->nInjected();
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::writeParticles(Ostream& os, const gathered& g) const
{
    os.precision(17);
    os.writeEntry("nParticles", g.id.size());
    os.writeEntry("nextId", nextId_);
    os.writeEntry("id", g.id);
    os.writeEntry("position", g.position);
    os.writeEntry("velocity", g.velocity);
    os.writeEntry("angularVelocity", g.omega);
    os.writeEntry("radius", g.radius);

    os.beginBlock("statistics");
    os.writeEntry("left", g.left);
    boundary_->writeStatistics(os, g.recycled);
    os.endBlock();
    boundary_->writeState(os);

    os.writeEntry("historyParticle", g.hp);
    os.writeEntry("historyPartner", g.hq);
    os.writeEntry("historyIsWall", g.hw);
    os.writeEntry("historyStretch", g.hs);

    // Integrator state for an exact restart
    os.writeEntry("force", g.force);
    os.writeEntry("torque", g.torque);
    os.writeEntry("referencePosition", g.reference);
    os.writeEntry("forcesValid", g.forcesValid);
    os.writeEntry("demTime", g.demTime);
    return os.good();
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::writeData(Ostream& os) const
{
    gathered g;
    localParticles(g);
    return writeParticles(os, g);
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
    // Parallel runs: all processors' particles gathered on the master and
    // written as the undecomposed <case>/<time>/particles (the file a
    // serial run writes, sorted by id, no neighbour-list reference
    // positions: a restart builds a list of its own; the forces are those
    // of the positions written), so that a run restarts in parallel or,
    // after reconstructPar of the fluid fields, serially
    gathered g;
    if (exchange_)
    {
        gatherParticles(g, true);
        g.left = returnReduce(nLeft_, sumOp<label>());
        g.recycled = returnReduce(boundary_->nInjected(), sumOp<label>());
        g.forcesValid = returnReduce(system_->exportState().forcesValid, andOp<bool>());
        g.demTime = writtenDemTime();
        if (!Pstream::master()) return true;
    }
    else
    {
        localParticles(g);
    }
    // ASCII with round-trip precision: the restart reads back the same
    // doubles (binary lists inside a dictionary do not read back in v1912).
    // Written to particles.tmp and renamed when complete: a killed run
    // leaves no particles file that looks valid (see checkStartTime)
    // Into the current time directory, as regIOobject::writeObject does
    const_cast<demCloudImpl<Dim>&>(*this).instance() = mesh_.time().timeName();
    const fileName dir
    (
        exchange_ ? fileName(mesh_.time().globalPath()/mesh_.time().timeName()) : path()
    );
    mkDir(dir);
    const word ext(cmp == IOstream::COMPRESSED ? ".gz" : "");
    const fileName file(dir/name());
    const fileName tmp(file + ".tmp");
    bool ok = false;
    {
        OFstream os(tmp, IOstream::ASCII, ver, cmp);
        ok = os.good() && writeHeader(os) && writeParticles(os, g);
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
