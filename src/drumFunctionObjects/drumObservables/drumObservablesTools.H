/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rotatingGranularInterFoam
   \\    /   O peration     |
    \\  /    A nd           | An add-on to OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
    GPL-3.0-or-later.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any
    later version. It is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; see <http://www.gnu.org/licenses/>.

Description
    Helpers shared by the source files of class
    Foam::functionObjects::drumObservables (internal to the class, not
    part of its interface): the NaN of the output, gathering lists from all
    processors, writing a value or nan (or null in JSON), and looking a
    field up in the registry or reading it from the current time.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_drumObservablesTools_H
#define functionObjects_drumObservablesTools_H

#include "fvMesh.H"
#include "DynamicList.H"
#include "Ostream.H"
#include "autoPtr.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
namespace drumObservablesTools
{

const scalar NaN = std::numeric_limits<scalar>::quiet_NaN();

//- Gather a list from all processors onto all processors (appended in
//  processor order)
template<class T>
void allGatherAppend(DynamicList<T>& list)
{
    if (!Pstream::parRun())
    {
        return;
    }
    List<List<T>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = list;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    list.clear();
    for (const List<T>& l : all)
    {
        list.append(l);
    }
}

//- Write a value or nan
inline void writeValue(Ostream& os, const bool valid, const scalar v)
{
    if (valid && std::isfinite(v))
    {
        os << v;
    }
    else
    {
        os << "nan";
    }
}

//- A value or null (JSON)
inline void writeJson(Ostream& os, const scalar v)
{
    if (std::isfinite(v))
    {
        os << v;
    }
    else
    {
        os << "null";
    }
}

//- Field from the registry, or read from the current time (held)
template<class FieldType>
const FieldType* lookupOrRead
(
    const fvMesh& mesh,
    const word& name,
    autoPtr<FieldType>& holder
)
{
    if (mesh.foundObject<FieldType>(name))
    {
        return &mesh.lookupObject<FieldType>(name);
    }
    IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<FieldType>(true))
    {
        holder.reset(new FieldType(io, mesh));
        return holder.get();
    }
    return nullptr;
}

} // End namespace drumObservablesTools
} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
